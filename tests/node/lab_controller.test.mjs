// Node tests of the lab controller (no browser, no wasm): a fake engine answers its jobs, a
// fake view records what the page would show, a fake location holds the URL.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createLabController, PROGRESS_AFTER_MS } from '../../www/lab_controller.js';

const SCHEMA = [{
  lab: 'demo',
  fields: [
    { path: 'gain', kind: 'number', group: 'G' },
    { path: 'mode', kind: 'select', group: 'G' },
    { path: 'table', kind: 'json' },
  ],
}];
const PRESETS = [
  { name: 'one', description: 'first', config: { lab: 'demo', gain: 1, mode: 'a', table: [1] } },
  { name: 'two', description: 'second', config: { lab: 'demo', gain: 2, mode: 'b', table: [2] } },
];

/** A fake engine: records jobs; the test answers them. */
function fakeEngine() {
  const jobs = [];
  return {
    jobs,
    run(runs, hooks) {
      const job = { runs, hooks, cancelled: false, advances: [], id: jobs.length + 1, waiting: false };
      job.handle = {
        id: job.id,
        cancel: () => { job.cancelled = true; },
        advance: (s) => { if (job.waiting) return false; job.waiting = true; job.advances.push(s); return true; },
      };
      jobs.push(job);
      return job.handle;
    },
  };
}

/** A chunk for `job` with the runs at time `t`; `done` when they have ended; `summary`: more
 * of each run's summary. */
function chunk(job, { t = 1, done = true, rows = 2, summary = {} } = {}) {
  job.waiting = false;
  job.hooks.chunk({
    job: job.id,
    parts: job.runs.map((r) => ({
      key: r.key,
      traces: [{ names: ['t', 'y'], from: 0, rows, columns: { t: new Float64Array(rows), y: new Float64Array(rows).fill(r.config.gain) } }],
      summary: { gain: r.config.gain, outcome: { status: done ? 'completed' : 'running' }, ...summary },
      snapshot: null,
      info: null,
      time: t,
      tEnd: 10,
      finished: done,
    })),
    skipped: [],
    progress: done ? 1 : t / 10,
    done,
  });
}

function setup(search = '?lab=demo', lab = {}) {
  const engine = fakeEngine();
  const log = { errors: [], general: [], urls: [], configs: [], progress: [], renders: 0 };
  let now = 0;
  const view = {
    config: (c) => log.configs.push(c),
    error: (path, message) => { log.errors.push([path, message]); return path !== ''; },
    clearErrors: () => log.errors.push('cleared'),
    general: (t) => log.general.push(t),
    status: () => {},
    progress: (f) => log.progress.push(f),
    reset: () => {},
    render: () => { log.renders += 1; },
  };
  const c = createLabController({
    lab: { name: 'demo', defaultPreset: 'one', ...lab },
    engine,
    presets: PRESETS,
    schema: SCHEMA,
    view,
    location: { search: () => search, replace: (q) => log.urls.push(q) },
    clock: () => now,
  });
  return { c, engine, log, tick: (ms) => { now += ms; } };
}

test('a link opens its preset with the overrides the schema knows, and refuses the rest', () => {
  const { c, engine, log } = setup('?lab=demo&preset=two&gain=5&nope=1&__proto__.polluted=1&table.0=9');
  c.start();
  assert.equal(engine.jobs.length, 1);
  assert.deepEqual(engine.jobs[0].runs[0].config, { lab: 'demo', gain: 5, mode: 'b', table: [9] });
  assert.equal({}.polluted, undefined, 'Object.prototype is untouched');
  chunk(engine.jobs[0]);
  assert.match(log.general.at(-1), /Ignored link settings the demo lab does not have: nope, __proto__\.polluted/);
  assert.equal(c.state.config.gain, 5);
  assert.match(log.urls.at(-1), /preset=two&gain=5&table\.0=9$/);
});

test('an invalid link shows the preset and says why', () => {
  const { c, engine, log } = setup('?lab=demo&preset=one&gain=-1');
  c.start();
  engine.jobs[0].hooks.rejected({ message: 'gain must be > 0, got -1', field: 'gain' });
  assert.equal(engine.jobs.length, 2);
  assert.deepEqual(engine.jobs[1].runs[0].config, PRESETS[0].config);
  chunk(engine.jobs[1]);
  assert.match(log.general.at(-1), /The link's settings were not valid, so the preset is shown: gain must be > 0/);
  assert.deepEqual(c.state.overrides, {});
});

test('edit -> validate -> run: a valid edit replaces the run once the worker accepts it', () => {
  const { c, engine, log } = setup();
  c.start();
  chunk(engine.jobs[0]);
  c.edit('gain', 3);
  assert.equal(c.state.config.gain, 1, 'the run on screen stays until the new one starts');
  chunk(engine.jobs[1], { done: false, t: 0.5 });
  assert.equal(c.state.config.gain, 3);
  assert.equal(c.state.running, true);
  assert.deepEqual(c.state.overrides, { gain: 3 });
  assert.match(log.urls.at(-1), /gain=3/);
  assert.equal(c.state.runs[0].buffers[0].get('y')[0], 3);
});

test('a run kept while its best fit is still coming takes the fit when it comes (issue 27)', () => {
  const { c, engine } = setup();
  c.start();
  chunk(engine.jobs[0], { summary: { best_fit_pending: true, best_fit_max_error: null } });
  const pin = c.keep();
  assert.equal(pin.summary.best_fit_pending, true);
  chunk(engine.jobs[0], { summary: { best_fit_pending: false, best_fit_max_error: 3.5 } });
  assert.equal(pin.summary.best_fit_max_error, 3.5);
  assert.equal(pin.source, null, 'the pin no longer holds the run');
  // A pin of a whole summary holds no run, and a later chunk does not touch it.
  const whole = c.keep();
  assert.equal(whole.source, null);
  chunk(engine.jobs[0], { summary: { best_fit_pending: false, best_fit_max_error: 9 } });
  assert.equal(whole.summary.best_fit_max_error, 3.5);
});

test('an invalid edit shows its message beside the field and keeps the last valid run', () => {
  const { c, engine, log } = setup();
  c.start();
  chunk(engine.jobs[0]);
  c.edit('gain', -3);
  engine.jobs[1].hooks.rejected({ message: 'gain must be > 0, got -3', field: 'gain' });
  assert.deepEqual(log.errors.at(-1), ['gain', 'gain must be > 0, got -3']);
  assert.equal(c.state.config.gain, 1);
  assert.equal(c.state.job, engine.jobs[0].handle, 'the valid run stays');
  assert.doesNotMatch(log.urls.at(-1), /gain/);
  // The refused entry is the draft the next edit builds on (like a form).
  c.edit('mode', 'b');
  assert.deepEqual(engine.jobs[2].runs[0].config, { lab: 'demo', gain: -3, mode: 'b', table: [1] });
});

test('the latest edit wins: older jobs are cancelled when a newer one starts', () => {
  const { c, engine } = setup();
  c.start();
  chunk(engine.jobs[0]);
  c.edit('gain', 2);
  c.edit('gain', 4);
  assert.deepEqual(engine.jobs[2].runs[0].config.gain, 4, 'edits build on the newest settings');
  chunk(engine.jobs[2], { done: false });
  assert.equal(engine.jobs[1].cancelled, true);
  assert.equal(engine.jobs[0].cancelled, true);
  assert.equal(c.state.config.gain, 4);
  // A late chunk of a cancelled job changes nothing.
  chunk(engine.jobs[1]);
  assert.equal(c.state.config.gain, 4);
});

test('a long run shows its progress after half a second and can be cancelled', () => {
  const { c, engine, log, tick } = setup();
  c.start();
  chunk(engine.jobs[0], { done: false, t: 0.1 });
  assert.equal(log.progress.at(-1), null);
  tick(PROGRESS_AFTER_MS + 1);
  chunk(engine.jobs[0], { done: false, t: 2 });
  assert.equal(log.progress.at(-1), 0.2);
  c.cancel();
  assert.equal(engine.jobs[0].cancelled, true);
  assert.equal(c.state.running, false);
  assert.equal(log.progress.at(-1), null);
  assert.match(log.general.at(-1), /Cancelled at t = 2\.000 s/);
});

test('play, pause and speed: the worker is asked for speed x real time, one request at a time', () => {
  const { c, engine } = setup();
  c.start();
  chunk(engine.jobs[0]);
  c.play(); // the runs had ended: a fresh play job from t = 0
  const job = engine.jobs[1];
  chunk(job, { done: false, t: 0 });
  assert.equal(c.state.playing, true);
  c.setSpeed(10);
  c.frame(1000);
  c.frame(1016);
  assert.equal(job.advances.length, 1);
  assert.ok(Math.abs(job.advances[0] - 0.16) < 1e-9, `${job.advances[0]}`);
  c.frame(1032); // the last request is unanswered: nothing new is sent
  assert.equal(job.advances.length, 1);
  chunk(job, { done: false, t: 0.16 });
  c.frame(1048);
  assert.equal(job.advances.length, 2);
  assert.ok(Math.abs(job.advances[1] - 0.32) < 1e-9, 'the time owed meanwhile is asked for too');
  c.play();
  assert.equal(c.state.playing, false);
  chunk(job, { done: false, t: 0.48 });
  c.frame(1064);
  assert.equal(job.advances.length, 2, 'paused: no requests');
});

test('a failed worker is reported and the run is no longer shown as running', () => {
  const { c, engine, log } = setup();
  c.start();
  chunk(engine.jobs[0], { done: false });
  engine.jobs[0].hooks.failed('the simulation did not answer within 4 s, so it was stopped and the simulator restarted');
  assert.equal(c.state.running, false);
  assert.match(log.general.at(-1), /did not answer within 4 s/);
});

test('lanes: the charted value first, then the chosen ones; kept in the URL', () => {
  const lab = { choices: { legend: 'Lanes', field: 'mode', defaults: ['a'] } };
  const { c, engine, log } = setup('?lab=demo&lanes=a,b&preset=two', lab);
  c.start();
  assert.deepEqual(engine.jobs[0].runs.map((r) => r.key), ['b', 'a'], 'preset two charts mode b');
  assert.deepEqual(engine.jobs[0].runs.map((r) => r.config.mode), ['b', 'a']);
  chunk(engine.jobs[0]);
  c.setLanes(['b']);
  chunk(engine.jobs[1]);
  assert.match(log.urls.at(-1), /lanes=b/);
});

test('a change pushes a history entry, the first load and Back do not, and Back restores', () => {
  const engine = fakeEngine();
  let search = '?lab=demo&preset=one';
  const pushed = [];
  const replaced = [];
  const view = { config: () => {}, error: () => true, clearErrors: () => {}, general: () => {}, status: () => {}, progress: () => {}, reset: () => {}, render: () => {} };
  const c = createLabController({
    lab: { name: 'demo', defaultPreset: 'one', speeds: [1, 10] },
    engine,
    presets: PRESETS,
    schema: SCHEMA,
    view,
    location: { search: () => search, replace: (q) => { replaced.push(q); search = q; }, push: (q) => { pushed.push(q); search = q; } },
  });
  c.start();
  chunk(engine.jobs[0]);
  assert.deepEqual(pushed, [], 'opening the page adds no entry');
  c.edit('gain', 4);
  chunk(engine.jobs[1]);
  c.loadPreset('two');
  chunk(engine.jobs[2]);
  assert.deepEqual(pushed, ['?lab=demo&preset=one&gain=4', '?lab=demo&preset=two']);
  // The speed rides in the link without an entry of its own.
  c.setSpeed(10);
  assert.equal(replaced.at(-1), '?lab=demo&preset=two&speed=10');
  // Back: the browser shows the previous query; the controller restores it, pushing nothing.
  c.restore('?lab=demo&preset=one&gain=4');
  chunk(engine.jobs[3]);
  assert.equal(c.state.preset, 'one');
  assert.equal(c.state.config.gain, 4);
  assert.equal(c.state.speed, 1);
  assert.equal(pushed.length, 2);
});

test('lanes split over two workers arrive out of order: the runs keep the lanes\' order, and a lane left out is named', () => {
  const lab = { choices: { legend: 'Lanes', field: 'mode', defaults: ['a'] } };
  const { c, engine, log } = setup('?lab=demo&lanes=a,b,c&preset=two', lab);
  c.start();
  const job = engine.jobs[0];
  const order = job.runs.map((r) => r.key);
  assert.deepEqual(order, ['b', 'a', 'c']);
  const part = (key, done) => ({
    key,
    traces: [{ names: ['t', 'y'], from: 0, rows: 1, columns: { t: new Float64Array(1), y: new Float64Array(1) } }],
    summary: { outcome: { status: 'completed' } },
    snapshot: null,
    info: null,
    time: 1,
    tEnd: 1,
    finished: done,
  });
  // The first worker's half (the charted run and every second lane), then the second's.
  job.hooks.chunk({ job: job.id, parts: [part('b', true), part('c', true)], skipped: [], progress: 0, done: false, order });
  job.hooks.chunk({ job: job.id, parts: [], skipped: [{ key: 'a', message: 'mode a is refused here' }], progress: 1, done: true, order });
  assert.deepEqual(c.state.runs.map((r) => r.key), ['b', 'c']);
  assert.match(log.general.at(-1), /left out: mode a is refused here/);
  // And when both halves have parts, the lanes' order holds.
  c.setLanes(['a', 'c']);
  const next = engine.jobs[1];
  const o2 = next.runs.map((r) => r.key);
  next.hooks.chunk({ job: next.id, parts: [part('c', true)], skipped: [], progress: 0.5, done: false, order: o2 });
  next.hooks.chunk({ job: next.id, parts: [part('b', true), part('a', true)], skipped: [], progress: 1, done: true, order: o2 });
  assert.deepEqual(c.state.runs.map((r) => r.key), o2);
});
