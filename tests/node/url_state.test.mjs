// Unit tests of the page's URL state and configuration editing (no browser needed).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readState, formatState, parseValue } from '../../www/url_state.js';
import { applyOverrides, fieldOfMessage, getPath, withPath } from '../../www/config_edit.js';

test('URL state round-trips lab, preset, embed and typed overrides', () => {
  const state = {
    lab: 'tracking', preset: 'example2', embed: true,
    overrides: { 'controller.gamma_f': 2000, 'disturbance.kind': 'none', 'reference.levels': [1, -1, 0.5], 'controller.u_max': null },
  };
  const back = readState(formatState(state));
  assert.deepEqual(back, { ...state, present: false, panels: { params: true, tune: false, theory: false, more: false }, lanes: null, speed: null, lesson: null, refused: [] });
  assert.deepEqual(readState('', null, ['tracking', 'abs']), { lab: 'tracking', preset: null, embed: false, present: false, panels: { params: true, tune: false, theory: false, more: false }, overrides: {}, lanes: null, speed: null, lesson: null, refused: [] });
  const abs = { lab: 'abs', preset: 'abs-dry-smc', embed: false, overrides: { 'brake.delay': 0.02 }, lanes: 'none,fuzzy', speed: 10 };
  assert.deepEqual(readState(formatState(abs)), { ...abs, present: false, panels: { params: true, tune: false, theory: false, more: false }, lanes: ['none', 'fuzzy'], lesson: null, refused: [] });
  assert.deepEqual(readState(formatState({ ...abs, panels: { params: false, tune: true, theory: true } })).panels, { params: false, tune: true, theory: true, more: false });
  assert.deepEqual(readState(formatState({ ...abs, panels: { params: true, tune: false, theory: false, more: true } })).panels, { params: true, tune: false, theory: false, more: true });
  // A lesson loaded from a file is marked as such in the link (which cannot carry it).
  assert.deepEqual(readState(formatState({ ...abs, lesson: { id: 'my-band', step: 2, file: true } })).lesson, { id: 'my-band', step: 2, file: true });
  assert.deepEqual(readState('?lab=vss&more=1&lessonfile=1', [{ path: 'controller.q' }]).refused, []);
  assert.equal(readState(formatState({ ...abs, present: true })).present, true);
  // Speed 1 is the default and stays out of the link; a bad one is read as none.
  assert.equal(formatState({ ...abs, speed: 1 }).includes('speed'), false);
  assert.equal(readState('?speed=fast').speed, null);
  assert.equal(readState('?speed=-2').speed, null);
  // The open lesson and step; a bad id is none, a bad step is 1.
  assert.deepEqual(readState(formatState({ ...abs, lesson: { id: 'abs-delay', step: 2 } })).lesson, { id: 'abs-delay', step: 2 });
  assert.equal(readState('?lesson=Bad%20Id').lesson, null);
  assert.deepEqual(readState('?lesson=abs-delay&step=x').lesson, { id: 'abs-delay', step: 1 });
  assert.equal(readState('?lesson=abs-delay&step=2&controller.kind=fuzzy').overrides['step'], undefined);
  assert.equal(parseValue('none'), 'none');
  assert.equal(parseValue('1e-5'), 1e-5);
});

test('dotted paths read and write nested fields without touching the original', () => {
  const base = { controller: { s: [40], mu: 250 }, dt: 2e-5 };
  const next = withPath(base, 'controller.s.0', 30);
  assert.equal(getPath(next, 'controller.s.0'), 30);
  assert.equal(base.controller.s[0], 40);
  const all = applyOverrides(base, { 'controller.mu': 100, dt: 1e-5 });
  assert.deepEqual(all, { controller: { s: [40], mu: 100 }, dt: 1e-5 });
});

test('a validation message is matched to the field it names', () => {
  const paths = ['controller.mu', 'controller.theta_f_bounds.0', 'controller.theta_f_bounds.1', 'dt'];
  assert.equal(fieldOfMessage('controller.mu must be > 0, got 0', paths), 'controller.mu');
  assert.equal(fieldOfMessage('dt must be > 0, got 0', paths), 'dt');
  assert.equal(fieldOfMessage('controller.theta_f_bounds must be [lower, upper]', paths), null);
  assert.equal(fieldOfMessage('controller.theta_f_bounds.1 is invalid', paths), 'controller.theta_f_bounds.1');
});

test('links are data: prototype keys, unknown paths and oversized values are refused', async () => {
  const { knownPath, MAX_VALUE_CHARS } = await import('../../www/url_state.js');
  const fields = [{ path: 'controller.gamma_f', kind: 'number' }, { path: 'road', kind: 'json' }];
  const s = readState(`?lab=abs&controller.gamma_f=2&road.1.surface=ice&__proto__.polluted=1&road.constructor.x=1&a.prototype=2&x=${'9'.repeat(MAX_VALUE_CHARS + 1)}`, fields);
  assert.deepEqual(s.overrides, { 'controller.gamma_f': 2, 'road.1.surface': 'ice' });
  assert.equal(s.refused.length, 4);
  assert.equal({}.polluted, undefined);
  assert.equal(knownPath('road.__proto__', fields), false);
  // The labs are the module's: a link to none of them opens the first; without the list, a
  // name-shaped lab is read as it is and anything else as none.
  assert.equal(readState('?lab=<script>', null, ['tracking', 'abs']).lab, 'tracking');
  assert.equal(readState('?lab=abs', null, ['tracking', 'abs']).lab, 'abs');
  assert.equal(readState('?lab=vehicle', null, ['tracking', 'abs']).lab, 'tracking');
  assert.equal(readState('?lab=<script>').lab, null);
  assert.equal(readState('?lab=vehicle').lab, 'vehicle');
});

test('paths with prototype keys are refused when read or written', () => {
  for (const bad of ['__proto__.polluted', 'a.constructor.prototype.x', 'prototype', 'a..b']) {
    assert.throws(() => withPath({}, bad, 1), /is not a field path/);
    assert.throws(() => getPath({}, bad), /is not a field path/);
  }
  assert.equal({}.polluted, undefined);
  assert.equal(getPath({ a: 1 }, 'toString'), undefined, 'inherited members are not fields');
});
