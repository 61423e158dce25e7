// Node tests of the export helpers: the CSV text of a trace and the paths at which a loaded
// configuration differs from the preset it is kept on.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fileName, jsonDepth, MAX_DEPTH, readConfigFile, traceCsv } from '../../www/export.js';
import { diffPaths } from '../../www/config_edit.js';
import { applyOverrides } from '../../www/config_edit.js';
import { TraceBuffer } from '../../www/trace_buffer.js';

test('a trace becomes CSV with its names and round-trip numbers', () => {
  const b = new TraceBuffer(['t', 'x']);
  b.append({ from: 0, rows: 3, columns: { t: Float64Array.of(0, 0.1, 0.2), x: Float64Array.of(1e-7, NaN, 0.1 + 0.2) } });
  assert.equal(traceCsv(b), 't,x\n0,1e-7\n0.1,NaN\n0.2,0.30000000000000004\n');
  const back = traceCsv(b).trim().split('\n').slice(1).map((r) => r.split(',').map(Number));
  assert.equal(back[2][1], 0.1 + 0.2);
});

test('the paths of a loaded configuration rebuild it from the preset', () => {
  const base = { lab: 'abs', v0_kmh: 100, controller: { kind: 'smc', gain: 12 }, road: [{ from_m: 0, surface: 'asphalt_dry' }] };
  const loaded = { lab: 'abs', v0_kmh: 80, controller: { kind: 'smc', gain: 12, extra: 1 }, road: [{ from_m: 0, surface: 'snow' }] };
  const diff = diffPaths(base, loaded);
  assert.deepEqual(diff, { v0_kmh: 80, 'controller.extra': 1, road: [{ from_m: 0, surface: 'snow' }] });
  assert.deepEqual(applyOverrides(base, diff), loaded);
  assert.deepEqual(diffPaths(base, structuredClone(base)), {});
});

test('file names keep to safe characters', () => {
  assert.equal(fileName('abs-dry-smc', 'csv'), 'smclab-abs-dry-smc.csv');
  assert.equal(fileName('a/b c', 'png'), 'smclab-a-b-c.png');
});

test('Up and Down step a number by a tenth of its order of magnitude, within its bounds', async () => {
  const { stepValue } = await import('../../www/form.js');
  assert.equal(stepValue({ kind: 'number' }, '250', 1), 260);
  assert.equal(stepValue({ kind: 'number' }, '250', -1, 10), 150);
  assert.equal(stepValue({ kind: 'number' }, '0.005', 1), 0.0051);
  assert.equal(stepValue({ kind: 'number' }, '0', -1), -0.1);
  assert.equal(stepValue({ kind: 'integer', min: 1 }, '1', -1), 1);
  assert.equal(stepValue({ kind: 'number', max: 400 }, '399', 1, 10), 400);
  assert.equal(stepValue({ kind: 'number' }, 'abc', 1), null);
});

test('a loaded file deeper than the module takes is refused before it is posted', async () => {
  assert.equal(jsonDepth(1), 0);
  assert.equal(jsonDepth([]), 1);
  assert.equal(jsonDepth({ a: [[1]] }), 3);
  const nest = (n) => `${'['.repeat(n)}1${']'.repeat(n)}`;
  // The CLI's rule: 64 levels in all, the file's own object the first.
  const file = (name, text) => ({ name, text: async () => text });
  const ok = await readConfigFile(file('ok.json', `{"a":${nest(MAX_DEPTH - 1)}}`));
  assert.ok(ok.config, ok.error);
  const deep = await readConfigFile(file('deep.json', `{"a":${nest(MAX_DEPTH)}}`));
  assert.match(deep.error, /^deep\.json is nested deeper than 64 levels/);
  // 100,000 levels: walked without recursion (or refused by the parser itself), never thrown.
  const huge = await readConfigFile(file('huge.json', `{"a":${nest(100000)}}`));
  assert.match(huge.error, /^huge\.json is nested (deeper than 64 levels|too deeply)/);
  assert.equal(jsonDepth(JSON.parse(nest(100000)), 64), 65, 'given up past the limit');
});

test('a slider maps its positions onto the span, linear or logarithmic, and back', async () => {
  const { sliderPosition, sliderValue, SLIDER_STEPS } = await import('../../www/form.js');
  const log = { min: 1, max: 1000, log: true };
  const lin = { min: 0, max: 200 };
  // The ends exactly; the middle of a log span is the geometric mean.
  assert.equal(sliderValue(log, 0), 1);
  assert.equal(sliderValue(log, SLIDER_STEPS), 1000);
  assert.equal(sliderValue(log, SLIDER_STEPS / 2), 31.6);
  assert.equal(sliderValue(lin, SLIDER_STEPS / 4), 50);
  assert.equal(sliderValue({ min: 10, max: 1e4, log: true }, 101, 'integer'), 327);
  // Back: every position's value sits at that position.
  for (const s of [log, lin, { min: 0.01, max: 100, log: true }]) {
    for (let p = 0; p <= SLIDER_STEPS; p++) assert.equal(sliderPosition(s, sliderValue(s, p)).position, p, `${JSON.stringify(s)} at ${p}`);
  }
  // A value beyond the span sits at its end and says so; one inside does not.
  assert.deepEqual(sliderPosition(lin, 2033.7), { position: SLIDER_STEPS, beyond: true });
  assert.deepEqual(sliderPosition(log, 0), { position: 0, beyond: true });
  assert.deepEqual(sliderPosition(log, 250), { position: Math.round(200 * Math.log(250) / Math.log(1000)), beyond: false });
});
