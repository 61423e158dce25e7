// Browser tests of issue 28, items 5 and 6: on a phone an equation's number goes under its
// equation instead of over it; the Tune table scrolls inside its box; a chart's title keeps
// clear of its PNG button; a kept run made after a live change is labelled with the change
// and its time; the VSS sigma chart's PNG keeps sigma in its file name. (The dark theme's
// contrast is axe's, in access_page.test.mjs.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const overlaps = (a, b) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;

test('at 390 px no equation number prints over its equation', async () => {
  for (const lab of ['tracking', 'vss', 'abs']) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&theory=1`, { width: 390, height: 900 });
    await page.waitForSelector('#theory[data-ready="1"]', { state: 'attached' });
    const eqs = await page.evaluate(() => [...document.querySelectorAll('#theory .katex-display')].map((d) => {
      const tag = d.querySelector('.katex-tag');
      if (!tag) return null;
      const t = tag.getBoundingClientRect();
      const bases = [...d.querySelectorAll('.katex-html > .katex-base')].map((b) => b.getBoundingClientRect());
      return { tag: { left: t.left, right: t.right, top: t.top, bottom: t.bottom }, bases: bases.map((b) => ({ left: b.left, right: b.right, top: b.top, bottom: b.bottom })) };
    }).filter(Boolean));
    assert.ok(eqs.length >= (lab === 'abs' ? 1 : 4), `${lab}: ${eqs.length} numbered equations`);
    for (const [i, e] of eqs.entries()) {
      for (const b of e.bases) assert.equal(overlaps(e.tag, b), false, `${lab}: equation ${i + 1}'s number over it`);
    }
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('at 390 px the Tune table scrolls inside its box and the page does not scroll sideways', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&tune=1`, { width: 390, height: 900 });
  await page.waitForSelector('#tune-genes', { state: 'attached' });
  const r = await page.evaluate(() => {
    const box = document.querySelector('.tune-genes-scroll');
    return { page: document.documentElement.scrollWidth, box: box.getBoundingClientRect().right, inputs: [...document.querySelectorAll('#tune-genes input, #tune-genes select')].map((i) => i.getAttribute('aria-label')) };
  });
  assert.ok(r.page <= 391, `the page is ${r.page} px wide`);
  assert.ok(r.box <= 391, `the table's box ends at ${r.box} px`);
  assert.ok(r.inputs.length >= 9, `${r.inputs.length} entries`);
  for (const label of r.inputs) assert.match(label ?? '', /^gene \d+: /);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a chart\'s title keeps clear of its PNG button, on a phone and a desktop', async () => {
  for (const [lab, width] of [['tracking', 390], ['tracking', 1280], ['vss', 390], ['abs', 390]]) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}`, { width, height: 900 });
    const hits = await page.evaluate(() => [...document.querySelectorAll('.chart')].flatMap((c) => {
      const title = c.querySelector('.u-title');
      const png = c.querySelector('.chart-png');
      if (!title || !png) return [];
      const range = document.createRange();
      range.selectNodeContents(title);
      const p = png.getBoundingClientRect();
      return [...range.getClientRects()].filter((r) => r.left < p.right && p.left < r.right && r.top < p.bottom && p.top < r.bottom).map(() => title.textContent);
    }));
    assert.deepEqual(hits, [], `${lab} at ${width} px`);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('a run kept after a live change says the change and when; the sigma chart\'s PNG is named for sigma', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2&speed=0.5`);
  await page.click('#play');
  await page.waitForFunction(() => { const s = window.smclab.controller.state; return s.playing && s.play && !s.pending.length && s.runs[0]?.time > 0.3; });
  await page.evaluate(() => window.smclab.controller.edit('controller.gamma_f', 100));
  await page.waitForFunction(() => /changed at t = /.test(document.querySelector('#config-error').textContent));
  await page.click('#play'); // pause
  await page.click('#keep-run');
  const label = await page.textContent('#pins .pin-label');
  assert.match(label, /^Kept 1 \(part\): example2 · controller\.gamma_f = 100 from t = \d+\.\d{3} s$/);
  assert.deepEqual(errors, []);
  await page.close();
  const vss = await open(run.browser, `${run.url}?lab=vss`);
  const sigma = vss.page.locator('.chart', { hasText: 'σ' }).first();
  const [download] = await Promise.all([vss.page.waitForEvent('download'), sigma.locator('.chart-png').click()]);
  assert.match(download.suggestedFilename(), /sigma/);
  assert.deepEqual(vss.errors, []);
  await vss.page.close();
});
