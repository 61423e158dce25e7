// Browser end-to-end tests of the ABS tab of the built page (dist/).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const roadHash = (page) => page.evaluate(() => document.querySelector('#road').toDataURL());
const distances = (page) => page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#summary tr[data-key]')]
  .map((r) => [r.dataset.key, r.querySelector('td.distance').textContent])));

test('the ABS tab loads with every lane stopped and its distance shown', async () => {
  const { page, errors, foreign } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc`);
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  const d = await distances(page);
  assert.deepEqual(Object.keys(d), ['none', 'bang_bang', 'fuzzy', 'sliding_mode', 'surface_id']);
  for (const v of Object.values(d)) assert.match(v, /^\d+(\.\d+)? m$/);
  // Locked wheels stop far beyond the sliding-mode lane.
  assert.ok(parseFloat(d.none) > 1.3 * parseFloat(d.sliding_mode), JSON.stringify(d));
  assert.match(await page.textContent('#status'), /ideal 33\.6 m/);
  assert.equal(await page.locator('#charts canvas').count() >= 4, true);
  await page.close();
});

test('at a 50 ms delay the status line gives the dead time\'s bound, which no law beats (issue 24)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc-predictor`);
  await page.waitForFunction(() => /no law below/.test(document.querySelector('#status')?.textContent ?? ''));
  assert.match(await page.textContent('#status'), /ideal 33\.6 m · no law below 35\.0 m with the 50 ms delay \(×1\.041\)/);
  for (const v of Object.values(await distances(page))) if (/ m$/.test(v)) assert.ok(parseFloat(v) >= 35.0, v);
  assert.deepEqual(errors, []);
  await page.close();
});

test('play moves the cars and the lanes fill in their distances as they stop', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-wet-fuzzy&lanes=none,fuzzy`);
  await page.click('#reset');
  await page.waitForTimeout(100);
  const before = await roadHash(page);
  assert.deepEqual(await distances(page), { none: '…', fuzzy: '…' });
  await page.click('#play');
  await page.waitForTimeout(700);
  const during = await roadHash(page);
  assert.notEqual(during, before, 'the cars did not move');
  // Faster playback to the end: every lane gets its stopping distance.
  await page.selectOption('#speed', '50');
  await page.waitForFunction(() => [...document.querySelectorAll('#summary td.distance')].every((c) => c.textContent.endsWith(' m')), null, { timeout: 20000 });
  const d = await distances(page);
  assert.ok(parseFloat(d.none) > parseFloat(d.fuzzy), JSON.stringify(d));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a lane change, a parameter and a bad entry: URL kept, message beside the field', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc`);
  const first = await distances(page);
  await page.fill('.field[data-path="brake.delay"] input', '0.03');
  await page.press('.field[data-path="brake.delay"] input', 'Enter');
  await page.waitForFunction((v) => document.querySelector('#summary tr[data-key="sliding_mode"] td.distance').textContent !== v, first.sliding_mode);
  assert.match(page.url(), /brake\.delay=0\.03/);
  await page.fill('.field[data-path="brake.lag"] input', '-1');
  await page.press('.field[data-path="brake.lag"] input', 'Enter');
  const msg = page.locator('.field[data-path="brake.lag"] .error');
  await msg.waitFor();
  assert.equal(await msg.textContent(), 'brake.lag must be > 0, got -1');
  await page.uncheck('.lane-group input[value="bang_bang"]');
  await page.waitForFunction(() => !document.querySelector('#summary tr[data-key="bang_bang"]'));
  assert.doesNotMatch(new URL(page.url()).searchParams.get('lanes'), /bang_bang/);
  await page.close();
});

test('the delay sweep draws stopping distance against delay, with the predictor beside the slip laws', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc&lanes=none,sliding_mode`);
  await page.click('#sweep');
  await page.waitForSelector('#sweep-chart canvas', { timeout: 30000 });
  const legend = await page.textContent('#sweep-chart');
  assert.match(legend, /sliding mode \[24\] \+ predictor/);
  assert.doesNotMatch(legend, /no ABS \+ predictor/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('identification by fit draws the fitted curve over the true one', async () => {
  const base = `${run.url}?lab=abs&preset=abs-dry-smc&controller.kind=surface_id&lanes=surface_id`;
  const curve = (page) => page.evaluate(() => document.querySelector('#mu-slip').toDataURL());
  const catalogue = await open(run.browser, `${base}&controller.id_method=catalogue`);
  const without = await curve(catalogue.page);
  assert.deepEqual(catalogue.errors, []);
  await catalogue.page.close();
  const { page, errors } = await open(run.browser, `${base}&controller.id_method=fit`);
  assert.equal(await page.locator('.field[data-path="controller.id_method"] select').inputValue(), 'fit');
  assert.equal(await page.locator('.field[data-path="controller.id_dither"] input').count(), 1);
  assert.notEqual(await curve(page), without, 'no fitted curve drawn');
  assert.match(await page.textContent('#mu-slip-caption, figure:has(#mu-slip) figcaption'), /fitted curve/);
  // The summary table lists the fitted optimum slip (dry asphalt's optimum is near 0.17).
  const optimum = parseFloat(await page.textContent('#summary td.fitted-optimum'));
  assert.ok(optimum > 0.1 && optimum < 0.25, String(optimum));
  // On dry asphalt, a catalogue road, the fit leaves the steering to the table and says so.
  assert.match(await page.textContent('#summary td.fitted-optimum'), /\(asphalt_dry steers\)/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('realistic sensors chart the estimated speed and the tone-wheel readings beside the truth', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc-sensed&lanes=sliding_mode`);
  assert.deepEqual(errors, []);
  assert.equal(await page.locator('.field[data-path="sensors.mode"] select').inputValue(), 'realistic');
  assert.equal(await page.locator('.field[data-path="sensors.teeth"] input').inputValue(), '48');
  assert.match(await page.textContent('#charts .u-title'), /senses/);
  const legend = await page.textContent('#charts .chart');
  assert.match(legend, /v_ref \(estimated\)/);
  assert.match(legend, /ωR sensed/);
  const err = await page.textContent('#summary td.speed-error');
  assert.match(err, /^0\.\d+ m\/s$/);
  // Ideal sensing: the sensed series and the column go.
  await page.selectOption('.field[data-path="sensors.mode"] select', 'ideal');
  await page.waitForFunction(() => !document.querySelector('#summary td.speed-error'));
  assert.doesNotMatch(await page.textContent('#charts .chart'), /v_ref/);
  assert.equal(await page.locator('.field[data-path="sensors.teeth"]').isVisible(), false);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the road view never draws one label over another, and the ideal keeps its label', async () => {
  for (const preset of ['abs-dry-smc', 'dry-to-ice', 'abs-snow-id']) {
    const { page } = await open(run.browser, `${run.url}?lab=abs&preset=${preset}`);
    const boxes = JSON.parse(await page.getAttribute('#road', 'data-labels'));
    // Every segment's name, the ideal's label and at least two scale marks are drawn.
    const segments = await page.evaluate(() => window.smclab.controller.state.runs[0].info.segments.length);
    assert.ok(boxes.length >= segments + 3, `${preset}: ${boxes.length} labels for ${segments} segments`);
    for (let a = 0; a < boxes.length; a++) {
      for (let b = a + 1; b < boxes.length; b++) {
        const [p, q] = [boxes[a], boxes[b]];
        const overlap = p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3];
        assert.equal(overlap, false, `${preset}: labels ${JSON.stringify(p)} and ${JSON.stringify(q)} overlap`);
      }
    }
    await page.close();
  }
});

test('the predictor preset holds the pressure at low speed and says when the hold took over', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-wet-smc-predictor&lanes=sliding_mode`);
  await page.waitForSelector('#summary td.hold-since', { timeout: 30000 });
  // The form shows the hold's speed from the preset (7 m/s) in the controller group.
  assert.equal(parseFloat(await page.locator('.field[data-path="controller.hold_speed"] input').inputValue()), 7);
  // The car is at 7 m/s about 2.7 s into the stop from 100 km/h on wet asphalt.
  await page.waitForFunction(() => /\d/.test(document.querySelector('#summary td.hold-since')?.textContent ?? ''), null, { timeout: 30000 });
  const since = parseFloat(await page.textContent('#summary td.hold-since'));
  assert.ok(since > 2.5 && since < 3.2, `hold from ${since} s`);
  assert.deepEqual(errors, []);
  await page.close();
});
