// Browser tests of the themes (issue 13, part 4): the page follows the system's light or dark
// scheme, its charts' axes take the theme's ink, and the lanes use the colour-blind-safe
// Okabe-Ito palette.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

/** Relative luminance of a CSS `rgb(r, g, b)` colour, 0 (black) to 1 (white). */
function luminance(css) {
  const [r, g, b] = css.match(/\d+(\.\d+)?/g).slice(0, 3).map((v) => Number(v) / 255);
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

async function look(scheme) {
  const context = await run.browser.newContext({ colorScheme: scheme, viewport: { width: 1400, height: 1000 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${run.url}?lab=abs&preset=abs-dry-smc`);
  await page.waitForSelector('.lab[data-run="done"]');
  const seen = await page.evaluate(() => ({
    body: getComputedStyle(document.documentElement).backgroundColor,
    panel: getComputedStyle(document.querySelector('.summary-box')).backgroundColor,
    text: getComputedStyle(document.body).color,
    swatch: getComputedStyle(document.querySelector('.swatch')).backgroundColor,
    axis: window.smclab.makeChart(document.createElement('div'), { title: 't', series: [{ label: 'a' }] }).plot.axes[0].stroke(),
  }));
  await context.close();
  return { ...seen, errors };
}

test('the dark scheme darkens the ground and lightens the ink, the light one the reverse', async () => {
  const dark = await look('dark');
  const light = await look('light');
  assert.ok(luminance(dark.body) < 0.15 && luminance(dark.panel) < 0.2, `dark ground ${dark.body}, ${dark.panel}`);
  assert.ok(luminance(dark.text) > 0.7, `dark text ${dark.text}`);
  assert.ok(luminance(light.body) > 0.9 && luminance(light.text) < 0.2, `light ${light.body} / ${light.text}`);
  // The charts' axes take the theme's ink.
  assert.equal(dark.axis.toLowerCase(), '#e4e7eb');
  assert.equal(light.axis.toLowerCase(), '#1b1f24');
  assert.deepEqual([...dark.errors, ...light.errors], []);
});

test('the lanes use the Okabe-Ito palette', async () => {
  const { swatch } = await look('light');
  assert.equal(swatch, 'rgb(0, 114, 178)');
});
