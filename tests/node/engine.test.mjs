// Node tests of the engine client: jobs and their messages, and the watchdog that terminates
// and restarts a worker that stops answering (fake workers, a fake clock and timer).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createEngine } from '../../www/engine/client.js';

function harness({ answer = true } = {}) {
  const workers = [];
  let now = 0;
  let tick = null;
  const timer = { setInterval: (f) => { tick = f; return 1; }, clearInterval: () => {} };
  const createWorker = () => {
    const w = {
      sent: [],
      terminated: false,
      postMessage(msg) {
        this.sent.push(msg);
        if (msg.type === 'init' && answer) queueMicrotask(() => this.onmessage({ data: { type: 'ready', presets: [], schema: [] } }));
      },
      terminate() { this.terminated = true; },
      reply(data) { this.onmessage({ data }); },
    };
    workers.push(w);
    return w;
  };
  const engine = createEngine({ createWorker, module: 'MODULE', budgetMs: 1000, clock: () => now, timer });
  return { engine, workers, advance: (ms) => { now += ms; tick(); } };
}

test('the worker gets the compiled module, and a job its runs', async () => {
  const { engine, workers } = harness();
  await engine.ready;
  assert.deepEqual(workers[0].sent[0], { type: 'init', module: 'MODULE' });
  const chunks = [];
  const job = engine.run([{ key: 'a', config: {} }], { chunk: (m) => chunks.push(m), rejected: () => {} });
  assert.equal(workers[0].sent[1].type, 'run');
  workers[0].reply({ type: 'chunk', job: job.id, parts: [], done: false });
  workers[0].reply({ type: 'chunk', job: job.id + 99, parts: [], done: false });
  assert.equal(chunks.length, 1, 'messages of other jobs are ignored');
  job.cancel();
  assert.deepEqual(workers[0].sent.at(-1), { type: 'cancel', job: job.id });
  workers[0].reply({ type: 'chunk', job: job.id, parts: [], done: true });
  assert.equal(chunks.length, 1, 'a cancelled job hears nothing more');
});

test('a silent worker is terminated and restarted, and the waiting job is told', async () => {
  const { engine, workers, advance } = harness();
  await engine.ready;
  let failed = null;
  engine.run([{ key: 'a', config: {} }], { chunk: () => {}, rejected: () => {}, failed: (m) => { failed = m; } });
  advance(900);
  assert.equal(workers.length, 1, 'within the budget nothing happens');
  advance(200);
  assert.equal(workers[0].terminated, true);
  assert.equal(workers.length, 2, 'a fresh worker replaces it');
  assert.deepEqual(workers[1].sent[0], { type: 'init', module: 'MODULE' });
  assert.match(failed, /did not answer within 1 s/);
  assert.equal(engine.restarts(), 1);
});

test('a streaming job that keeps answering is never stopped; an idle worker is not watched', async () => {
  const { engine, workers, advance } = harness();
  await engine.ready;
  const job = engine.run([{ key: 'a', config: {} }], { chunk: () => {}, rejected: () => {} });
  for (let i = 0; i < 20; i++) {
    advance(500);
    workers[0].reply({ type: 'chunk', job: job.id, parts: [], done: i === 19 });
  }
  advance(5000);
  assert.equal(workers.length, 1);
  assert.equal(engine.restarts(), 0);
});

test('play: one advance at a time, and the watchdog waits for its answer only', async () => {
  const { engine, workers, advance } = harness();
  await engine.ready;
  const job = engine.run([{ key: 'a', config: {} }], { play: true, chunk: () => {}, rejected: () => {} });
  workers[0].reply({ type: 'chunk', job: job.id, parts: [], done: false });
  advance(3000); // paused at t = 0: nothing is owed
  assert.equal(engine.restarts(), 0);
  assert.equal(job.advance(0.1), true);
  assert.equal(job.advance(0.1), false, 'the last advance is unanswered');
  workers[0].reply({ type: 'chunk', job: job.id, parts: [], done: false });
  assert.equal(job.advance(0.1), true);
  advance(1500);
  assert.equal(engine.restarts(), 1, 'an unanswered advance trips the watchdog');
});
