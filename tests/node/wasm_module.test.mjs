// The wasm module's JS surface under hostile arguments (issue 25, items 5 and 6): a config
// whose getter throws, a Proxy, a BigInt; arguments of the wrong type; a road of 10^6
// segments. Each is a named Error, and the object goes on working after it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as smc from '../../www/pkg/smclab.js';

smc.initSync({ module: readFileSync(new URL('../../www/pkg/smclab_bg.wasm', import.meta.url)) });
const preset = (name) => structuredClone(smc.presets().find((p) => p.name === name).config);

test('a failed retune leaves the Simulation usable', () => {
  const config = preset('example1');
  config.t_end = 0.2;
  const sim = new smc.Simulation(config);
  sim.advance(0.01);
  const getter = structuredClone(config);
  Object.defineProperty(getter, 'controller', { enumerable: true, get() { throw new Error('boom'); } });
  const proxy = new Proxy(structuredClone(config), { get() { throw new Error('trap'); }, ownKeys() { throw new Error('trap'); } });
  const bigint = { ...structuredClone(config), seed: 10n };
  for (const [bad, message] of [[getter, /configuration cannot be read: boom/], [proxy, /configuration cannot be read: trap/], [bigint, /configuration cannot be read: .*BigInt/]]) {
    assert.throws(() => sim.retune(bad), message);
    // The next calls on the same object work: no "recursive use of an object detected".
    assert.ok(sim.time() > 0);
    sim.advance(0.01);
  }
  const live = structuredClone(config);
  live.controller.gamma_f = 2000;
  sim.retune(live);
  sim.run();
  assert.ok(sim.finished());
  assert.equal(sim.outcome().status, 'completed');
});

test('arguments of the wrong type are named errors, never a trap', () => {
  assert.throws(() => smc.schema({}), /^Error: lab must be one of tracking, abs, vss/);
  assert.throws(() => smc.schema(5), /got number/);
  assert.equal(smc.schema().length, 4);
  assert.equal(smc.schema('abs').lab, 'abs');
  const tuner = new smc.Tuner(smc.tuningSpecs()['tune-sphere-4d']);
  assert.throws(() => tuner.cost({}), /unit must be an array of numbers, got object/);
  assert.throws(() => tuner.cost([0.5, 'x', 0.5, 0.5]), /unit must be an array of numbers, got string at index 1/);
  assert.throws(() => tuner.tell([1, 2]), /costs must hold one cost for each of the 40 individuals asked, got 2/);
  assert.ok(Number.isFinite(tuner.cost([0.5, 0.5, 0.5, 0.5])), 'a number for genes of the right kind');
  const lesson = smc.lessons().find((l) => l.id === 'vss-gao-band');
  const sim = new smc.Simulation(preset('vss-double-integrator-gao'));
  sim.run();
  assert.throws(() => smc.checkGoal(lesson.steps[0].goal, sim.summary(), 'controller.eps'), /changed must be an array of strings, got string/);
  assert.equal(typeof smc.checkGoal(lesson.steps[0].goal, sim.summary(), []).met, 'boolean');
});

test('a road of 10^6 segments is refused before it is read', () => {
  const abs = preset('abs-dry-smc');
  const road = new Array(1_000_000).fill(abs.road[0]);
  for (const call of [() => new smc.Simulation({ ...abs, road }), () => smc.validate({ ...abs, road })]) {
    assert.throws(call, /road must list 1 to 1000 segments, got 1000000/);
  }
  // A road whose length getter throws is named too.
  const hostile = { ...abs, road: new Proxy([], { get(t, k) { if (k === 'length') throw new Error('no length'); return t[k]; } }) };
  assert.throws(() => smc.validate(hostile), /configuration cannot be read: no length/);
});
