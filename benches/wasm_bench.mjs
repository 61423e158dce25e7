// Closed-loop RK4 steps per second in the wasm build under node: Example 2 on the fuzzy
// system, and on a 12-unit RBF network and the self-organising network, each the median of
// several full runs through the same wasm API the page uses. The presets run in turn within
// each round, so a network's ratio to the fuzzy figure is also taken round by round (the
// median of those ratios), which a drift of the machine's speed over the minute does not
// move. `npm run bench` runs it; `SMCLAB_BENCH_ONLY=1` runs the fuzzy preset alone.
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';
import { initSync, presets, Simulation } from '../www/pkg/smclab.js';

const RUNS = 9;
const TARGET = 2.5e6;
const NETWORK_TARGET = 0.5;
const NETWORKS = process.env.SMCLAB_BENCH_ONLY ? [] : ['example2-rbf', 'example2-self-organising'];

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
const configs = names.map((n) => presets().find((p) => p.name === n).config);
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
// Issue 14's budget for the module: 300 kB, 120 kB gzipped.
const brotli = brotliCompressSync(wasm, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length;
console.log(`wasm module: ${kB(size)} (budget 300 kB), gzip -9 ${kB(gzipSync(wasm, { level: 9 }).length)} (budget 120 kB), brotli ${kB(brotli)}`);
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
