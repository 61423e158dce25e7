// Closed-loop RK4 steps per second in the wasm build under node: Example 2 on the fuzzy
// system, and on a 12-unit RBF network and the self-organising network, each the median of
// several full runs through the same wasm API the page uses. `npm run bench` runs it.
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { initSync, presets, Simulation } from '../www/pkg/smclab.js';

const RUNS = 9;
const TARGET = 2.5e6;
const NETWORK_TARGET = 0.5;

initSync({ module: await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url)) });

function measure(name) {
  const config = presets().find((p) => p.name === name).config;
  const rates = [];
  for (let i = 0; i < RUNS; i++) {
    const sim = new Simulation(config);
    const start = performance.now();
    sim.run();
    const secs = (performance.now() - start) / 1000;
    rates.push(sim.summary().steps / secs);
    sim.free();
  }
  rates.sort((a, b) => a - b);
  return [rates[RUNS >> 1], rates[0], rates[RUNS - 1]];
}

const m = (v) => (v / 1e6).toFixed(3);
const [fuzzy, lo, hi] = measure('example2');
const size = (await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url))).length;
console.log(
  `example2 wasm (node ${process.version}): median ${m(fuzzy)} M steps/s over ${RUNS} runs ` +
    `(min ${m(lo)}, max ${m(hi)}); ${(fuzzy / TARGET).toFixed(2)} x the 2.5 M steps/s target; module ${(size / 1024).toFixed(0)} KiB`,
);
if (!process.env.SMCLAB_BENCH_ONLY) {
  for (const name of ['example2-rbf', 'example2-self-organising']) {
    const [median, a, b] = measure(name);
    console.log(`${name} wasm: median ${m(median)} M steps/s (min ${m(a)}, max ${m(b)}); ${(median / fuzzy).toFixed(2)} x the fuzzy figure (target ${NETWORK_TARGET})`);
  }
}
