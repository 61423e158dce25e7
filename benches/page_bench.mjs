// The page's budgets of issue 14 in headless Chromium, measured as a user meets them:
// - re-run: an edit of a parameter to the charted run's end drawn (every lane of the lab), and
//   to the first chunk of the new run drawn, medians of 5 edits per default preset (until
//   2026-12-24 both ended when the chunk reached the page's state, a frame before its draw);
// - playing at x1: the frame rate and the longest frame over 3 s of Example 2;
// - top speed: the simulated seconds per real second of each lab's default preset with a long
//   T at the lab's top speed.
// - drag: a slider dragged over 30 moves a frame apart (issue 28), the ms from its last move to
//   the whole run with the last value drawn, and how many runs the charts showed during it.
// Targets: re-run within 33 ms for every tracking and VSS preset, 100 ms for abs-dry-smc and
// 500 ms for dry-to-ice with its 7 lanes (issue 27); the first chart within 50 ms, 60 fps with
// no frame over 50 ms, x100 (issue 14). `npm run bench` runs it.
import { readFile } from 'node:fs/promises';
import { initSync, presets } from '../www/pkg/smclab.js';
import { start } from '../tests/node/browser.mjs';

const EDITS = 5;
const run = await start();
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];

async function page(query) {
  const p = await run.browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await p.goto(`${run.url}${query}`);
  await p.waitForSelector('.lab[data-run="done"]', { timeout: 120000 });
  return p;
}

/** Edits `path` to each of `values` in turn; per edit the ms to the first chunk on screen and
 * to the end of every run. */
async function rerun(p, path, values) {
  const first = [];
  const done = [];
  for (let i = 0; i < EDITS; i++) {
    const value = values[i % values.length];
    const r = await p.evaluate(({ path, value }) => new Promise((ok) => {
      const c = window.smclab.controller;
      const before = c.state.runs[0];
      const t0 = performance.now();
      let shown = null;
      c.edit(path, value);
      // On screen: the page draws a chunk in the animation frame after it came (lab_page.js's
      // frame, whose callback is registered before this one's), so a chunk is on screen when
      // a callback asked for after it came has run.
      const poll = () => {
        const s = c.state;
        if (shown === null && s.runs[0] && s.runs[0] !== before) {
          shown = -1;
          requestAnimationFrame(() => { shown = performance.now() - t0; });
        }
        if (shown !== null && !s.pending.length && s.runs.length && s.runs.every((x) => x.finished)) {
          requestAnimationFrame(() => ok({ shown, done: performance.now() - t0 }));
        } else setTimeout(poll, 0);
      };
      poll();
    }), { path, value });
    first.push(r.shown);
    done.push(r.done);
  }
  return { first: median(first), done: median(done) };
}

// Issue 27's targets: every tracking and VSS preset re-run within 33 ms (a frame at 30 fps),
// `abs-dry-smc` within 100 ms, `dry-to-ice` with all 7 lanes within 500 ms.
initSync({ module: await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url)) });
const TARGETS = { tracking: 33, vss: 33 };
const cases = [];
for (const { name, config } of presets()) {
  if (config.lab === 'tracking') cases.push([`?lab=tracking&preset=${name}`, 'controller.mu', [0.8 * config.controller.mu, config.controller.mu], name, TARGETS.tracking]);
  else if (config.lab === 'vss') cases.push([`?lab=vss&preset=${name}`, 'seed', [config.seed + 1, config.seed], `${name} (its laws)`, TARGETS.vss]);
}
const rows = [];
const missed = [];
let targeted = 0;
// `SMCLAB_BENCH_ONLY=<text>`: only the re-runs whose label contains it, and nothing else.
const only = process.env.SMCLAB_BENCH_ONLY;
for (const [query, path, values, label, target] of [
  ...cases,
  ['?lab=abs&preset=abs-dry-smc', 'controller.smc_gain', [40, 50], 'abs-dry-smc (default lanes)', 100],
  ['?lab=abs&preset=dry-to-ice&lanes=none,bang_bang,rule_based,fuzzy,sliding_mode,optimum_search,surface_id', 'controller.smc_gain', [40, 50], 'dry-to-ice, all lanes', 500],
  // Issue 29: a 10 s sine with dwell (one run) redrawn within 100 ms of an edit.
  ['?lab=vehicle&preset=vehicle-sine-with-dwell&manoeuvre.series=false&manoeuvre.a_deg=16.5&manoeuvre.amplitude_deg=49.5&manoeuvre.after_s=7.5714', 'manoeuvre.speed_kmh', [79, 80], 'vehicle 10 s sine with dwell', 100],
  // Issue 30: the same with ESC by controller II and the observer (the charted lane alone).
  ['?lab=vehicle&preset=vehicle-sine-with-dwell-esc&lanes=fuzzy&manoeuvre.series=false&manoeuvre.a_deg=16.5&manoeuvre.amplitude_deg=49.5&manoeuvre.after_s=7.5714', 'manoeuvre.speed_kmh', [79, 80], 'vehicle 10 s sine with dwell with ESC', 100],
  // The fixed step, for comparison (docs/integration.md), and the ABS lab's error control.
  ['?lab=tracking&preset=example1&integrator.method=rk4', 'controller.mu', [200, 250], 'example1, RK4'],
  ['?lab=tracking&preset=example2&integrator.method=rk4', 'controller.mu', [200, 250], 'example2, RK4'],
  ['?lab=tracking&preset=pendulum&integrator.method=rk4', 'controller.mu', [8, 10], 'pendulum, RK4'],
  ['?lab=abs&preset=abs-dry-smc&integrator.method=dormand_prince', 'controller.smc_gain', [40, 50], 'abs-dry-smc (default lanes), Dormand-Prince'],
  ['?lab=abs&preset=dry-to-ice&lanes=none,bang_bang,rule_based,fuzzy,sliding_mode,optimum_search,surface_id&integrator.method=dormand_prince', 'controller.smc_gain', [40, 50], 'dry-to-ice, all lanes, Dormand-Prince'],
].filter(([, , , label]) => !only || label.includes(only))) {
  const p = await page(query);
  const r = await rerun(p, path, values);
  const verdict = target === undefined ? '' : `; target at most ${target} ms: ${r.done <= target ? 'met' : 'NOT met'}`;
  if (target !== undefined) targeted += 1;
  if (target !== undefined && r.done > target) missed.push(label);
  rows.push(`${label}: re-run ${r.done.toFixed(0)} ms, first chunk on screen ${r.first.toFixed(0)} ms (medians of ${EDITS} edits)${verdict}`);
  await p.close();
}

// Drag to drawn (issue 28): the slider of `path` moved by a position a frame, 30 moves, as a
// hand drags it; from the last move to the whole run of its value on screen, and the runs
// drawn while it moved (the page sends a move only when the last change is answered).
async function dragLatency(p, path, dir) {
  return p.evaluate(({ path, dir }) => new Promise((ok) => {
    const c = window.smclab.controller;
    const range = document.querySelector(`.slider[data-path="${path}"] input[type="range"]`);
    const value = () => path.split('.').reduce((o, k) => o?.[k], c.state.config);
    const seen = new Set();
    let moves = 0;
    let last = 0;
    const move = () => {
      range.value = String(Number(range.value) + dir);
      range.dispatchEvent(new Event('input', { bubbles: true }));
      last = performance.now();
      moves += 1;
      if (moves < 30) requestAnimationFrame(move);
      else {
        range.dispatchEvent(new Event('change', { bubbles: true }));
        const want = Number(document.querySelector(`.field[data-path="${path}"] input`).value);
        const poll = () => {
          const s = c.state;
          if (!c.busy() && value() === want && s.runs.length && s.runs.every((r) => r.finished)) {
            requestAnimationFrame(() => ok({ ms: performance.now() - last, runs: seen.size }));
          } else setTimeout(poll, 0);
        };
        poll();
      }
    };
    const watch = () => {
      if (c.state.runs.length && c.state.runs.every((r) => r.finished)) seen.add(value());
      if (moves < 30) requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
    requestAnimationFrame(move);
  }), { path, dir });
}

for (const [query, path, dir, label] of [
  ['?lab=tracking&preset=example1', 'controller.mu', -1, 'example1, μ'],
  ['?lab=tracking&preset=pendulum', 'controller.mu', -1, 'pendulum, μ'],
  ['?lab=vss&preset=vss-double-integrator-gao', 'controller.q', -1, 'vss-double-integrator-gao, q'],
  ['?lab=abs&preset=abs-dry-smc', 'v0_kmh', -1, 'abs-dry-smc (default lanes), v_0'],
].filter(([, , , label]) => !only || `drag ${label}`.includes(only))) {
  const p = await page(query);
  const ms = [];
  const runs = [];
  for (let i = 0; i < 3; i++) {
    const r = await dragLatency(p, path, i % 2 ? 1 : -1);
    ms.push(r.ms);
    runs.push(r.runs);
  }
  rows.push(`drag ${label}: last move to its whole run drawn ${median(ms).toFixed(0)} ms (median of 3 drags of 30 moves), ${median(runs)} whole runs drawn during a drag`);
  await p.close();
}

if (!only) {
// Playing Example 2 and the vehicle's sine with dwell at x1 for 3 s: frame intervals.
for (const [query, label] of [['?lab=tracking&preset=example2', 'example2'], ['?lab=vehicle&preset=vehicle-sine-with-dwell&manoeuvre.series=false', 'vehicle-sine-with-dwell']]) {
  const p = await page(query);
  const r = await p.evaluate(() => new Promise((ok) => {
    window.smclab.controller.play();
    const gaps = [];
    let last = performance.now();
    const t0 = last;
    const frame = (now) => {
      gaps.push(now - last);
      last = now;
      if (now - t0 < 3000) requestAnimationFrame(frame);
      else ok(gaps);
    };
    requestAnimationFrame(frame);
  }));
  const gaps = r.slice(5);
  rows.push(`${label} playing at x1: ${(1000 / median(gaps)).toFixed(0)} fps (median frame ${median(gaps).toFixed(1)} ms), longest frame ${Math.max(...gaps).toFixed(0)} ms`);
  await p.close();
}

// Top speed on a long run.
for (const [query, label] of [
  ['?lab=tracking&preset=example2&t_end=200&speed=100', 'example2, T = 200 s, x100'],
  ['?lab=vss&preset=vss-double-integrator-gao&steps=40000&speed=10', 'vss-double-integrator-gao, 40,000 steps, x10'],
  ['?lab=abs&preset=abs-snow-smc&speed=10', 'abs-snow-smc, x10'],
  ['?lab=tracking&preset=example2&t_end=200&speed=100&integrator.method=rk4', 'example2, T = 200 s, x100, RK4'],
  ['?lab=abs&preset=abs-snow-smc&speed=10&integrator.method=dormand_prince', 'abs-snow-smc, x10, Dormand-Prince'],
]) {
  const p = await page(query);
  const rate = await p.evaluate(() => new Promise((ok) => {
    const c = window.smclab.controller;
    c.play();
    const start = performance.now();
    let t0 = null;
    const check = () => {
      const s = c.state;
      const now = performance.now();
      const sim = s.runs[0]?.time ?? 0;
      if (t0 === null && s.playing && s.play && !s.pending.length && sim > 0) t0 = { real: now, sim };
      if (t0 && (now - t0.real > 3000 || s.runs[0]?.finished)) ok((sim - t0.sim) / ((now - t0.real) / 1000));
      else if (now - start > 20000) ok(NaN);
      else setTimeout(check, 50);
    };
    check();
  }));
  rows.push(`${label}: ${rate.toFixed(1)} simulated s per real s`);
  await p.close();
}
}
for (const r of rows) console.log(`page: ${r}`);
console.log(`page: re-run targets missed by ${missed.length} of ${targeted} presets${missed.length ? `: ${missed.join(', ')}` : ''}`);
await run.close();
