// Browser tests of the custom element (issue 13, part 2): <smclab-lab> mounts a lab in any
// page, in embed mode, from its attributes, and follows a change of them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as smc from '../../www/pkg/smclab.js';
import { start } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

test('the example course page mounts two labs by their presets and settings', async () => {
  const page = await run.browser.newPage({ viewport: { width: 1100, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(new URL('embed-example.html', run.url).href);
  const frameOf = async (id) => {
    const handle = await page.waitForSelector(`#${id} iframe`);
    const frame = await handle.contentFrame();
    await frame.waitForSelector('.lab[data-run="done"]', { timeout: 60000 });
    return frame;
  };
  const abs = await frameOf('abs');
  assert.equal(await abs.inputValue('#preset'), 'abs-snow-id');
  assert.equal(await abs.evaluate(() => document.body.classList.contains('embed')), true);
  const vss = await frameOf('vss');
  assert.equal(await vss.inputValue('#preset'), 'vss-dc-motor-gao');
  assert.equal(await vss.inputValue('.field[data-path="controller.q"] input'), '20');
  // A new preset attribute reloads the lab.
  await page.evaluate(() => document.querySelector('#vss').setAttribute('preset', 'vss-unstable3-eq'));
  await page.waitForFunction(() => document.querySelector('#vss iframe').src.includes('preset=vss-unstable3-eq'));
  const again = await frameOf('vss');
  await again.waitForFunction(() => document.querySelector('#preset').value === 'vss-unstable3-eq');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the element finds the lab of every preset from its name', async () => {
  smc.initSync({ module: readFileSync(new URL('../../www/pkg/smclab_bg.wasm', import.meta.url)) });
  const presets = smc.presets().map((p) => [p.name, p.config.lab]);
  assert.ok(new Set(presets.map(([, lab]) => lab)).size >= 4);
  const page = await run.browser.newPage();
  await page.goto(new URL('embed-example.html', run.url).href);
  const wrong = await page.evaluate((presets) => {
    const Lab = customElements.get('smclab-lab');
    return presets.filter(([name, lab]) => {
      const el = new Lab();
      el.setAttribute('preset', name);
      return new URL(el.src()).searchParams.get('lab') !== lab;
    }).map(([name, lab]) => `${name} (${lab})`);
  }, presets);
  assert.deepEqual(wrong, []);
  // And a vehicle preset opens the vehicle test bed with that preset.
  await page.evaluate(() => {
    const el = document.createElement('smclab-lab');
    el.id = 'vehicle';
    el.setAttribute('preset', 'vehicle-sine-with-dwell');
    document.body.append(el);
  });
  const frame = await (await page.waitForSelector('#vehicle iframe')).contentFrame();
  await frame.waitForSelector('.lab[data-run="done"]', { timeout: 60000 });
  assert.equal(await frame.inputValue('#preset'), 'vehicle-sine-with-dwell');
  await page.close();
});
