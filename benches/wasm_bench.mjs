// Closed-loop RK4 steps per second in the wasm build under node: Example 2 on the fuzzy
// system, and on a 12-unit RBF network and the self-organising network, each the median of
// several full runs through the same wasm API the page uses. The presets run in turn within
// each round, so a network's ratio to the fuzzy figure is also taken round by round (the
// median of those ratios), which a drift of the machine's speed over the minute does not
// move. `npm run bench` runs it; `SMCLAB_BENCH_ONLY=1` runs the fuzzy preset alone.
//
// Issue 27's figures: Example 2 under RK4 beside the hand-written C loop of the same closed
// loop (benches/c_loop/example2.c, compiled natively at -O2; target: the wasm run at least 0.7
// of its speed), and the bare runs of example1, example2 and pendulum under the lab's default
// integrator (targets 5, 10 and 5 ms); the module's gzip size (target at most 450 kB).
import { execFileSync } from 'node:child_process';
import { rmSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';
import { initSync, labs, presets, Simulation } from '../www/pkg/smclab.js';

const RUNS = 9;
const TARGET = 2.5e6;
const NETWORK_TARGET = 0.5;
const NETWORKS = process.env.SMCLAB_BENCH_ONLY ? [] : ['example2-rbf', 'example2-self-organising'];
const GZIP_TARGET = 450e3;
const BARE_TARGETS = { example1: 5, example2: 10, pendulum: 5 };

initSync({ module: await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url)) });

function rate(config) {
  const sim = new Simulation(config);
  const start = performance.now();
  sim.run();
  const secs = (performance.now() - start) / 1000;
  const steps = sim.summary().steps;
  sim.free();
  return steps / secs;
}

const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
const names = ['example2', ...NETWORKS];
/** The preset's configuration under fixed-step RK4 (the lab's default is ROS34PW2). */
const rk4 = (name) => {
  const config = structuredClone(presets().find((p) => p.name === name).config);
  config.integrator.method = 'rk4';
  return config;
};
const configs = names.map(rk4);
const rates = names.map(() => []);
for (let round = 0; round < RUNS; round++) {
  configs.forEach((c, i) => rates[i].push(rate(c)));
}

const m = (v) => (v / 1e6).toFixed(3);
const fuzzy = median(rates[0]);
const wasm = await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url));
const size = wasm.length;
const kB = (n) => `${(n / 1000).toFixed(0)} kB`;
console.log(
  `example2 wasm (node ${process.version}): median ${m(fuzzy)} M steps/s over ${RUNS} runs ` +
    `(min ${m(Math.min(...rates[0]))}, max ${m(Math.max(...rates[0]))}); ${(fuzzy / TARGET).toFixed(2)} x the 2.5 M steps/s target; module ${(size / 1024).toFixed(0)} KiB`,
);
// The module's size: issue 27 holds its gzip size at 450 kB (the 300 kB goal is withdrawn).
// The served page loads the module of the lab it shows (www/pkg/labs/<lab>.wasm); the module
// of every lab serves node, the offline file and the tests, and is reported beside them.
const packed = (bytes) => ({
  gzip: gzipSync(bytes, { level: 9 }).length,
  brotli: brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length,
});
const whole = packed(wasm);
console.log(`wasm module of every lab (node, offline file): ${kB(size)}, gzip -9 ${kB(whole.gzip)} (${whole.gzip <= GZIP_TARGET ? 'within' : 'over'} ${kB(GZIP_TARGET)}), brotli ${kB(whole.brotli)}`);
const own = [];
for (const { lab } of labs()) {
  const bytes = await readFile(new URL(`../www/pkg/labs/${lab}.wasm`, import.meta.url)).catch(() => null);
  if (!bytes) continue;
  const p = packed(bytes);
  own.push(p.gzip);
  console.log(`  the ${lab} page's module: ${kB(bytes.length)}, gzip -9 ${kB(p.gzip)}, brotli ${kB(p.brotli)}`);
}
const largest = own.length ? Math.max(...own) : whole.gzip;
console.log(`wasm module a page loads, the largest: gzip -9 ${kB(largest)} (target at most ${kB(GZIP_TARGET)}: ${largest <= GZIP_TARGET ? 'met' : 'NOT met'})`);
NETWORKS.forEach((name, k) => {
  const r = rates[k + 1];
  const ratio = median(r.map((v, i) => v / rates[0][i]));
  console.log(
    `${name} wasm: median ${m(median(r))} M steps/s (min ${m(Math.min(...r))}, max ${m(Math.max(...r))}); ` +
      `${(median(r) / fuzzy).toFixed(2)} x the fuzzy figure, ${ratio.toFixed(2)} x round by round (target ${NETWORK_TARGET})`,
  );
});

if (!process.env.SMCLAB_BENCH_ONLY) {
  // An ABS run with ideal sensing and with realistic sensors, in turn.
  const abs = ['abs-dry-smc-ideal', 'abs-dry-smc'].map((n) => presets().find((p) => p.name === n).config);
  const absRates = abs.map(() => []);
  for (let round = 0; round < RUNS; round++) abs.forEach((c, i) => absRates[i].push(rate(c)));
  const [ideal, sensed] = absRates.map(median);
  console.log(`abs-dry-smc-ideal wasm (ideal sensors): median ${m(ideal)} M steps/s`);
  console.log(`abs-dry-smc wasm (realistic sensors): median ${m(sensed)} M steps/s; ${(sensed / ideal).toFixed(2)} x the ideal figure (target: at least 2/3)`);
}

// The bare run under the lab's default integrator: construction to summary, as a re-run costs
// the worker before the page draws anything.
/** `rounds` bare runs of `config`: the milliseconds of each and the last summary. */
function bareRuns(config, rounds = RUNS) {
  const ms = [];
  let summary;
  for (let round = 0; round < rounds; round++) {
    const start = performance.now();
    const sim = new Simulation(config);
    sim.run();
    summary = sim.summary();
    ms.push(performance.now() - start);
    sim.free();
  }
  return { ms, summary };
}

for (const [name, target] of Object.entries(BARE_TARGETS)) {
  const { ms, summary } = bareRuns(presets().find((p) => p.name === name).config);
  const med = median(ms);
  console.log(`${name} wasm bare run (${summary.integrator}, ${summary.steps} steps): median ${med.toFixed(2)} ms (min ${Math.min(...ms).toFixed(2)}); target at most ${target} ms: ${med <= target ? 'met' : 'NOT met'}`);
}

// The vehicle test bed (issue 29): one 10 s sine with dwell (a passing 3 A run, A given so
// that the slowly increasing steer is not in the time), construction to summary; target at most
// 20 ms. And the whole S7.9 series of the preset (A measured, 2 x 31 runs), for the record.
{
  const base = presets().find((p) => p.name === 'vehicle-sine-with-dwell').config;
  const one = structuredClone(base);
  Object.assign(one.manoeuvre, { series: false, a_deg: 16.5, amplitude_deg: 49.5, after_s: 10 - 0.5 - 1 / 0.7 - 0.5 });
  // Issue 30: the same run with ABS on each wheel, ESC by controller II and the sideslip
  // observer; target at most 30 ms.
  const esc = structuredClone(presets().find((p) => p.name === 'vehicle-sine-with-dwell-esc').config);
  Object.assign(esc.manoeuvre, one.manoeuvre);
  for (const [label, config, target] of [['vehicle 10 s sine with dwell', one, 20], ['vehicle 10 s sine with dwell with ESC and the observer', esc, 30], ['vehicle sine-with-dwell series', base, null]]) {
    const { ms, summary } = bareRuns(config, target ? RUNS : 3);
    const med = median(ms);
    const verdict = target ? `; target at most ${target} ms: ${med <= target ? 'met' : 'NOT met'}` : ` (${summary.fmvss.runs.length} runs)`;
    console.log(`${label} wasm bare run (${summary.integrator}, ${summary.steps} steps of ${summary.dt} s): median ${med.toFixed(2)} ms (min ${Math.min(...ms).toFixed(2)})${verdict}`);
  }
}

// Example 2 under RK4 in the wasm module beside the hand-written C loop, natively, round by
// round, once both are seen to give the same summary.
{
  const exe = join(tmpdir(), `smclab-c-loop-${process.pid}`);
  let built = true;
  try {
    execFileSync(process.env.CC ?? 'cc', ['-O2', '-o', exe, new URL('c_loop/example2.c', import.meta.url).pathname, '-lm']);
  } catch (e) {
    built = false;
    console.log(`example2 against the C loop: not measured (no C compiler: ${e.message.split('\n')[0]})`);
  }
  if (built) {
    const config = rk4('example2');
    const ratios = [];
    const [lab, c] = [[], []];
    for (let round = 0; round < RUNS; round++) {
      const sim = new Simulation(config);
      const start = performance.now();
      sim.run();
      lab.push(performance.now() - start);
      const summary = sim.summary();
      sim.free();
      const out = JSON.parse(execFileSync(exe, ['2', String(config.record_every)], { encoding: 'utf8' }));
      for (const key of ['max_abs_e', 'max_abs_u', 'max_k_s', 'control_energy', 'rms_e', 'steps']) {
        if (!(Math.abs(out[key] - summary[key]) <= 1e-9 * Math.abs(summary[key]))) throw new Error(`the C loop's ${key} ${out[key]} is not the lab's ${summary[key]}`);
      }
      c.push(out.ms[1]);
      ratios.push(out.ms[1] / lab.at(-1));
    }
    const r = median(ratios);
    console.log(`example2 wasm against the hand-written C loop (native): wasm ${median(lab).toFixed(1)} ms, C ${median(c).toFixed(1)} ms (medians); wasm at ${r.toFixed(2)} x the C loop's speed round by round (range ${Math.min(...ratios).toFixed(2)} to ${Math.max(...ratios).toFixed(2)}; target at least 0.7: ${r >= 0.7 ? 'met' : 'NOT met'})`);
    rmSync(exe, { force: true });
  }
}
