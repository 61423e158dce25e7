// Browser end-to-end tests of the vehicle test bed's tab (issue 29): the top-down view, the
// charts, the summary per lane and the FMVSS 126 table, from the module's own runs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const inked = (page, selector) => page.evaluate((s) => {
  const c = document.querySelector(s);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const seen = new Set();
  for (let i = 0; i < d.length; i += 4 * 7) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
  return seen.size;
}, selector);

test('the step steer draws the road, the car and its path, and settles at CommonRoad\'s yaw rate', async () => {
  const { page, errors, foreign } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-step-steer`);
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  assert.ok(await inked(page, '#top-view') > 20, 'the top view has a road, a path and a car');
  const row = await page.textContent('#summary tr[data-key="asphalt_dry"]');
  assert.match(row, /0\.3198 rad\/s/, row);
  assert.match(row, /completed/);
  for (const title of ['Yaw rate r', 'Sideslip β', 'Lateral acceleration a_y', 'Steering', 'Longitudinal slip κ']) {
    assert.match(await page.textContent('#charts'), new RegExp(title));
  }
  assert.equal(await page.locator('#fmvss').isHidden(), true, 'no FMVSS table for a step steer');
  await page.close();
});

test('lanes on other surfaces race the same manoeuvre, and each summary row says how it ended', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-brake-in-turn&lanes=asphalt_dry,asphalt_wet,snow`);
  assert.deepEqual(errors, []);
  const row = (k) => page.textContent(`#summary tr[data-key="${k}"]`);
  const [dry, wet, snow] = [await row('asphalt_dry'), await row('asphalt_wet'), await row('snow')];
  assert.equal(await page.getAttribute('#top-view', 'data-lanes'), '3', 'a strip of road a lane');
  const distance = (t) => Number(/°([\d.]+) m/.exec(t)?.[1]);
  assert.match(dry, /stopped at/);
  assert.ok(distance(wet) > 0 && distance(dry) > 0, `${wet} / ${dry}`);
  // On the wet road the braked turn turns further round.
  const heading = (t) => Number(/rad\/s(-?[\d.]+)°/.exec(t)?.[1]);
  assert.ok(heading(wet) > heading(dry), `${wet} against ${dry}`);
  // On snow the car has not stopped by t_max: no distance, and the row says why.
  assert.match(snow, /stopped at the t_max of 15 s/);
  assert.ok(Number.isNaN(distance(snow)), snow);
  await page.close();
});

test('the sine with dwell fills the FMVSS 126 table, each amplitude pass or fail as S5.2 says', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-sine-with-dwell`);
  assert.deepEqual(errors, []);
  await page.waitForFunction(() => /runs fail|every run passes/.test(document.querySelector('#fmvss h2')?.textContent ?? ''));
  const head = await page.textContent('#fmvss h2');
  assert.match(head, /A = 16\.5\d*° \(measured by S7\.6 on this car\)/);
  const rows = await page.$$eval('#fmvss tr', (trs) => trs.slice(1).map((tr) => [...tr.children].map((td) => td.textContent)));
  assert.equal(rows.length, 62);
  assert.deepEqual(rows.slice(0, 12).map((r) => r[7]), Array(12).fill('pass'), 'the small amplitudes pass');
  assert.equal(rows.at(-1)[7], 'FAIL');
  assert.match(head, /(\d+) of 62 runs fail/);
  assert.equal(await page.locator('#fmvss tr.fail').count(), Number(/(\d+) of 62/.exec(head)[1]));
  await page.close();
});

test('a bad field is named and the other settings stay', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-split-mu-brake&manoeuvre.speed_kmh=90`, undefined, { until: 'summary' });
  const input = page.locator('label.field[data-path="car.mass"] input');
  await input.fill('-5');
  await input.press('Enter');
  await page.waitForFunction(() => /car\.mass must be in/.test(document.body.textContent));
  assert.equal(await page.evaluate(() => window.smclab.controller.state.config.manoeuvre.speed_kmh), 90);
  await page.close();
});

test('the split-friction stop with ABS fills the trade-off table: select-low keeps the car straight where ABS on each wheel spins it (issue 30)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-split-mu-abs`);
  assert.deepEqual(errors, []);
  await page.waitForFunction(() => document.querySelectorAll('#split-mu tr[data-variant]').length === 5 && !/so far/.test(document.querySelector('#split-mu h2').textContent));
  const cells = (v) => page.$eval(`#split-mu tr[data-variant="${v}"]`, (tr) => [...tr.children].map((td) => td.textContent));
  const num = (t) => Number(/-?[\d.]+/.exec(t)[0]);
  const [none, abs, low, both] = [await cells('no ABS'), await cells('ABS'), await cells('ABS + select-low'), await cells('ABS + select-low + build-up')];
  assert.ok(num(none[1]) > 3 * num(low[1]), `${none} / ${low}`);
  assert.ok(num(abs[3]) > 90 && num(low[3]) < 30 && num(both[3]) < 30, `${abs} / ${low} / ${both}`);
  assert.ok(num(both[4]) < num(low[4]), `${both} / ${low}`);
  // The shown run is the preset's production setting: its summary row has the last row's stop.
  const shown = await page.textContent('#summary tr[data-key="asphalt_dry"]');
  assert.match(shown, new RegExp(`${both[1].replace(' m', '')} m`), shown);
  await page.close();
});

test('the sine with dwell with ESC races the car without ESC, the PID and each adaptive law: only the car without ESC fails S5.2, and the bound is drawn (issue 30)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-sine-with-dwell-esc`);
  assert.deepEqual(errors, []);
  const keys = ['fuzzy', 'off', 'pid', 'rbf', 'self_organising'];
  await page.waitForFunction((keys) => keys.every((k) => /pass|FAIL/.test(document.querySelector(`#summary tr[data-key="${k}"]`)?.textContent ?? '')), keys, { timeout: 120000 });
  const row = (k) => page.textContent(`#summary tr[data-key="${k}"]`);
  assert.match(await row('off'), /FAIL \(\d+ of \d+\)/);
  for (const k of ['fuzzy', 'pid', 'rbf', 'self_organising']) assert.match(await row(k), /pass/, `${k}: ${await row(k)}`);
  const charts = await page.textContent('#charts');
  assert.match(charts, /r_ref/);
  assert.match(charts, /Theorem 2's bound/);
  assert.match(charts, /corrective yaw moment/);
  const note = await page.textContent('#esc-note');
  assert.match(note, /^ESC, controller II \(44\), fuzzy system: .*Theorem 2's bound on \|σ\| 2\.449 rad\/s, 0 of \d+ samples past it while its assumptions held; the theorem assumes the moment asked is made, which fails while the law asks past M_max \([\d.]+ s\)/);
  assert.match(await page.textContent('#fmvss h2'), /every run passes/);
  await page.close();
});

test('the snow step races its ESC against the car without one: the ESC for a dry road spins the car that alone only understeers (issue 30)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-step-steer-snow-esc`);
  assert.deepEqual(errors, []);
  await page.waitForFunction(() => document.querySelector('#summary tr[data-key="off"]')?.textContent.includes('completed'), null, { timeout: 60000 });
  const head = await page.$$eval('#summary tr th', (t) => t.map((x) => x.textContent));
  const col = head.indexOf('heading change');
  assert.ok(col > 0, head.join('|'));
  const heading = async (k) => Number.parseFloat(await page.$eval(`#summary tr[data-key="${k}"]`, (r, col) => r.children[col].textContent, col));
  const rows = await page.$$eval('#summary tr[data-key]', (r) => r.map((x) => x.dataset.key));
  const own = rows.find((k) => !['off', 'asphalt_dry'].includes(k));
  assert.ok(own, rows.join(' '));
  const off = await heading('off');
  const esc = await heading(own);
  assert.ok(off < 35, `without ESC: ${off}`);
  assert.ok(esc > 100, `with the ESC for a dry road (${own}): ${esc}`);
  // The observer's model of a dry road is lost on snow, and the note says so.
  assert.match(await page.textContent('#esc-note'), /its tyre model lost for [\d.]+ s/);
  await page.close();
});
