// Browser tests of "Keep this run" (issue 13, part 3): a kept run is drawn faded under the
// live series of every chart and listed with its settings and its summary; several pins,
// each removable; in the tracking, VSS and ABS labs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, canvasHash } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

// The controller's runs all ended, with no job waiting (the page's data-run lags a frame).
const finished = async (page) => {
  await page.waitForFunction(() => { const s = window.smclab.controller.state; return !s.pending.length && s.runs.length && s.runs.every((r) => r.finished); });
  await nextFrame(page);
};
const nextFrame = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
const pinLabels = (page) => page.$$eval('#pins .pin-label', (ls) => ls.map((l) => l.textContent));

test('tracking: two kept runs overlay the charts, list their settings and summaries, and go again', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  assert.equal(await page.isHidden('#pins'), true);
  const bare = await canvasHash(page);
  await page.click('#keep-run');
  await page.waitForSelector('#pins .pin');
  await nextFrame(page);
  // The same run under its own pin: the faded copy lies under the live lines.
  assert.notEqual(await canvasHash(page), bare, 'the kept run is drawn');
  await page.fill('.field[data-path="controller.eps1"] input', '0.5');
  await page.press('.field[data-path="controller.eps1"] input', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.eps1') === '0.5');
  await finished(page);
  // K keeps the second.
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('k');
  await page.waitForFunction(() => document.querySelectorAll('#pins .pin-label').length === 2);
  const labels = await pinLabels(page);
  assert.match(labels[0], /^Kept 1: example1$/);
  assert.match(labels[1], /^Kept 2: example1 · controller\.eps1 = 0\.5$/);
  // The summary has a column a kept run, beside this run's (drawn with the next frame).
  await page.waitForFunction(() => document.querySelectorAll('#summary tr.runs th').length === 5);
  const heads = await page.$$eval('#summary tr.runs th', (t) => t.map((x) => x.textContent));
  assert.deepEqual(heads.filter(Boolean), ['this run', 'kept 1', 'kept 2']);
  const row = await page.$$eval('#summary tr[data-key="max_abs_e_after_0_5s"] td.value', (t) => t.map((x) => x.textContent));
  assert.equal(row.length, 3);
  assert.equal(row[0], row[2], 'kept 2 is this run');
  assert.notEqual(row[0], row[1], 'kept 1 had other epsilons');
  // A kept run outlives a preset change.
  await page.selectOption('#preset', 'example2');
  await finished(page);
  assert.equal((await pinLabels(page)).length, 2);
  await page.click('#pins li[data-pin="pin-1"] .pin-remove');
  assert.deepEqual(await pinLabels(page), [labels[1]]);
  const withOne = await canvasHash(page);
  await page.click('#pins .pin-remove');
  assert.equal(await page.isHidden('#pins'), true);
  await nextFrame(page);
  assert.notEqual(await canvasHash(page), withOne, 'the overlay went with the pin');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a kept run widens the axes to show itself', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1&t_end=4`);
  await page.click('#keep-run');
  await page.fill('.field[data-path="t_end"] input', '2');
  await page.press('.field[data-path="t_end"] input', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('t_end') === '2');
  await finished(page);
  // The x axis of the first chart still reaches the kept run's 4 s.
  const xMax = await page.evaluate(() => document.querySelector('#charts .chart').uplot.scales.x.max);
  assert.ok(xMax >= 3.99, `x axis to ${xMax}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('VSS and ABS: a kept run is drawn and gets its summary row', async () => {
  for (const [lab, preset] of [['vss', 'vss-double-integrator-gao'], ['abs', 'abs-dry-smc']]) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&preset=${preset}`);
    const bare = await page.evaluate(() => [...document.querySelectorAll('canvas')].map((c) => c.toDataURL()).join('|'));
    await page.click('#keep-run');
    await page.waitForSelector('#summary tr.kept');
    await nextFrame(page);
    const kept = await page.$eval('#summary tr.kept th', (t) => t.textContent);
    assert.match(kept, /^kept 1 \(/, lab);
    const after = await page.evaluate(() => [...document.querySelectorAll('canvas')].map((c) => c.toDataURL()).join('|'));
    assert.notEqual(after, bare, `${lab}: the kept run is drawn`);
    assert.deepEqual(errors, [], lab);
    await page.close();
  }
});
