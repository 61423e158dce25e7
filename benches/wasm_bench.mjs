// Closed-loop RK4 steps per second for Example 2 in the wasm build under node: the median of
// several full runs through the same wasm API the page uses. `npm run bench` runs it.
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { initSync, presets, Simulation } from '../www/pkg/smclab.js';

const RUNS = 9;
const TARGET = 2.5e6;

initSync({ module: await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url)) });
const config = presets().find((p) => p.name === 'example2').config;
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
const median = rates[RUNS >> 1];
const size = (await readFile(new URL('../www/pkg/smclab_bg.wasm', import.meta.url))).length;
console.log(
  `example2 wasm (node ${process.version}): median ${(median / 1e6).toFixed(3)} M steps/s over ${RUNS} runs ` +
    `(min ${(rates[0] / 1e6).toFixed(3)}, max ${(rates[RUNS - 1] / 1e6).toFixed(3)}); ` +
    `${(median / TARGET).toFixed(2)} x the 2.5 M steps/s target; module ${(size / 1024).toFixed(0)} KiB`,
);
