// One process's work for benches/wasm_instructions.sh: the module `file` initialised, best
// fits deferred as on the page, then `runs` runs of preset `name` (optionally under `method`),
// construction to summary. Under callgrind the difference between 1 + K runs and 1 is K runs'
// instructions, the start-up (nearly) cancelled.
import { readFile } from 'node:fs/promises';
import { deferFits, initSync, presets, Simulation } from '../www/pkg/smclab.js';

const [file, name, runs, method] = process.argv.slice(2);
initSync({ module: await readFile(file) });
deferFits(true);
const preset = presets().find((p) => p.name === name);
if (!preset) throw new Error(`no preset ${name}`);
const config = structuredClone(preset.config);
if (method) config.integrator.method = method;
for (let i = 0; i < Number(runs); i++) {
  const sim = new Simulation(config);
  sim.run();
  sim.summary();
  sim.free();
}
