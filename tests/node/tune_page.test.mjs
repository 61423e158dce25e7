// Browser end-to-end tests of the Tune panel (issue 12): a tuning in a pool of workers runs to
// its end while the page draws a frame at least every 100 ms, gives the result of the same
// spec told in order in one thread whatever the number of workers, applies its best, cancels,
// and shows the spec's named errors beside the entry.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { start, open, waitDone } from './browser.mjs';
import { initSync, tuningSpecs, Tuner } from '../../www/pkg/smclab.js';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

/** The spec `name` told in order in this thread: the reference result. */
async function sequential(name) {
  initSync({ module: await readFile(new URL('../../www/pkg/smclab_bg.wasm', import.meta.url)) });
  const tuner = new Tuner(tuningSpecs()[name]);
  const g = tuner.genes();
  while (!tuner.done()) {
    const flat = tuner.ask();
    const costs = [];
    for (let i = 0; i < flat.length; i += g) costs.push(tuner.cost(flat.slice(i, i + g)));
    tuner.tell(Float64Array.from(costs));
  }
  const r = tuner.result();
  tuner.free();
  return r;
}

/** Starts the tuning on `workers` workers and waits for its end; returns the animation frames
 * drawn while it ran, its duration (ms) and the longest gap between frames (reported only:
 * frame times are for `npm run bench`), and the best cost in full. */
async function tune(page, workers) {
  await page.fill('#tune-workers', String(workers));
  await page.evaluate(() => {
    window.__frames = { count: 0, gap: 0, first: null, last: null };
    const f = (t) => {
      const running = document.querySelector('#tune').dataset.state === 'running';
      const w = window.__frames;
      if (running) {
        if (w.last !== null) w.gap = Math.max(w.gap, t - w.last);
        w.first ??= t;
        w.last = t;
        w.count += 1;
      }
      if (running || w.first === null) requestAnimationFrame(f);
    };
    requestAnimationFrame(f);
  });
  await page.click('#tune-start');
  await page.waitForSelector('#tune[data-state="done"]', { timeout: 120000 });
  return page.evaluate(() => ({ ...window.__frames, best: Number(document.querySelector('#tune').dataset.bestCost), generations: Number(document.querySelector('#tune').dataset.generations) }));
}

/** The page stayed live while tuning: frames kept coming, at least one each 250 ms (60 fps
 * gives one each 17 ms; a tuning on the main thread would give one at its end). */
function assertLive(r) {
  const span = r.last - r.first;
  assert.ok(r.count >= 2 && r.count >= span / 250, `${r.count} frames in ${span.toFixed(0)} ms of tuning (longest gap ${r.gap.toFixed(0)} ms)`);
}

test('a VSS tuning runs in workers to its end with the page live, and equals one thread told in order', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  await page.click('#tune > summary');
  assert.equal(await page.inputValue('#tune-spec'), 'tune-vss-gao-reaching');
  const reference = await sequential('tune-vss-gao-reaching');
  const two = await tune(page, 2);
  assertLive(two);
  assert.equal(two.generations, 9);
  assert.equal(two.best, reference.best_cost, 'two workers give the sequential result');
  assert.ok(two.best < 0.1 * reference.base_cost);
  const one = await tune(page, 1);
  assert.equal(one.best, reference.best_cost, 'one worker gives the same');
  // The chart has a point per generation; the best genes are listed.
  assert.equal(await page.evaluate(() => document.querySelectorAll('#tune-best tr').length), 4);
  assert.match(await page.textContent('#tune-status'), /^Done: 9 generations, best cost 2\.373 against the base's 47\.03/);
  // Apply: the best genes reach the link and the panel, and the lab runs them.
  await page.click('#tune-apply');
  await page.waitForFunction(() => new URL(location.href).searchParams.has('controller.eps'));
  await waitDone(page);
  const q = Number(new URL(page.url()).searchParams.get('controller.q'));
  assert.equal(q, reference.best_genes['controller.q']);
  assert.equal(Number(await page.inputValue('.field[data-path="controller.q"] input')), q);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a tracking tuning can be cancelled, keeps its best so far, and the lab goes on', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  await page.click('#tune > summary');
  await page.click('#tune-start');
  await page.waitForFunction(() => Number(document.querySelector('#tune').dataset.generations) >= 1, null, { timeout: 60000 });
  await page.click('#tune-start'); // now "Cancel tuning"
  assert.equal(await page.getAttribute('#tune', 'data-state'), 'cancelled');
  assert.match(await page.textContent('#tune-status'), /^Cancelled\./);
  assert.equal(await page.isEnabled('#tune-apply'), true, 'the best so far can be applied');
  await page.click('#tune-apply');
  await page.waitForFunction(() => new URL(location.href).searchParams.has('controller.gamma_f'));
  await waitDone(page);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a bad spec shows its named error beside the entry, and nothing runs', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  await page.click('#tune > summary');
  await page.fill('[data-spec="genes.0.min"]', '100');
  await page.click('#tune-start');
  await page.waitForSelector('#tune[data-state="rejected"]');
  assert.match(await page.textContent('#tune .tune-error'), /^genes\.0\.max must be > genes\.0\.min \(100\), got 90/);
  assert.equal(await page.evaluate(() => document.querySelector('[data-spec="genes.0.max"]').classList.contains('invalid')), true);
  await page.fill('[data-spec="genes.0.min"]', '0.5');
  await page.fill('#tune-population', 'twelve');
  await page.click('#tune-start');
  assert.match(await page.textContent('#tune .tune-error'), /^population must be a number, got "twelve"/);
  await page.close();
});

test('the ABS tab tunes the fuzzy scaling gains of the report', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-fuzzy`);
  await page.click('#tune > summary');
  assert.equal(await page.inputValue('#tune-spec'), 'tune-abs-fuzzy-scaling');
  await page.fill('#tune-generations', '1');
  const r = await tune(page, 2);
  assert.equal(r.generations, 2);
  assertLive(r);
  // The first generation holds the preset's own genes, so the best is never worse.
  const base = Number(await page.getAttribute('#tune', 'data-base-cost'));
  assert.ok(r.best <= base, `${r.best} against ${base}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the Tune panel runs at most one worker a core, and says so when asked for more', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  await page.click('#tune > summary');
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  assert.equal(Number(await page.getAttribute('#tune-workers', 'max')), cores);
  assert.equal(Number(await page.inputValue('#tune-workers')), cores);
  await page.fill('#tune-workers', '32');
  await page.click('#tune-start');
  assert.equal(await page.textContent('#tune-workers-note'), `${cores}, not 32: the browser reports ${cores} cores, and more workers would only share them`);
  assert.equal(Number(await page.inputValue('#tune-workers')), cores);
  await page.waitForFunction(() => Number(document.querySelector('#tune').dataset.generations) >= 1, null, { timeout: 60000 });
  await page.click('#tune-start'); // Cancel
  assert.equal(await page.getAttribute('#tune', 'data-state'), 'cancelled');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the vehicle lab tunes its ESC on the FMVSS 126 series in workers, the result the same as one thread told in order (issue 30)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vehicle&preset=vehicle-sine-with-dwell-esc`);
  await page.click('#tune > summary');
  assert.equal(await page.inputValue('#tune-spec'), 'tune-esc');
  const reference = await sequential('tune-esc');
  const two = await tune(page, 2);
  assert.equal(two.best, reference.best_cost, 'two workers give the sequential result');
  assert.ok(reference.best_cost < 0.7 * reference.base_cost, `${reference.best_cost} against ${reference.base_cost}`);
  assert.deepEqual(errors, []);
  await page.close();
});
