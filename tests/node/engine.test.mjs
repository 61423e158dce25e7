// Node tests of the engine client: jobs and their messages, and the watchdog that terminates
// and restarts a worker that stops answering (fake workers, a fake clock and timer).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createEngine } from '../../www/engine/client.js';

function harness({ answer = true, parallel = false } = {}) {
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
  const engine = createEngine({ createWorker, module: 'MODULE', budgetMs: 1000, clock: () => now, timer, parallel });
  return { engine, workers, advance: (ms) => { now += ms; tick(); } };
}

test('the worker gets the compiled module, and a job its runs', async () => {
  const { engine, workers } = harness();
  await engine.ready;
  assert.deepEqual(workers[0].sent[0], { type: 'init', module: 'MODULE', lean: false });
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
  assert.deepEqual(workers[1].sent[0], { type: 'init', module: 'MODULE', lean: false });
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

/** Fake pool workers for a tuning of one gene: two generations of three individuals, the
 * cost of x being 10 x, each answered after its own delay so the costs come back out of
 * order; `told` records what the lead worker is told. */
function tuningHarness({ reject = false } = {}) {
  const workers = [];
  const told = [];
  let generation = 0;
  const createWorker = () => {
    const w = {
      sent: [],
      terminated: false,
      postMessage(msg) {
        this.sent.push(msg);
        const reply = (data, ms = 0) => setTimeout(() => !this.terminated && this.onmessage({ data: { job: msg.job, ...data } }), ms);
        if (msg.type === 'init') reply({ type: 'ready', presets: [], schema: [] });
        else if (msg.type === 'tune-open') reply(reject ? { type: 'failed', message: 'genes.0.max must be > genes.0.min (2), got 1', field: 'genes.0.max' } : { type: 'tune-opened', genes: 1 });
        else if (msg.type === 'tune-ask') reply({ type: 'tune-asked', unit: Float64Array.from(generation < 2 ? [0.3, 0.1, 0.2].map((x) => x + generation) : []) });
        else if (msg.type === 'tune-eval') reply({ type: 'tune-cost', index: msg.index, cost: 10 * msg.unit[0] }, 20 * ((msg.index * 7) % 3));
        else if (msg.type === 'tune-tell') {
          told.push(msg.costs);
          generation += 1;
          reply({ type: 'tune-told', record: { generation: generation - 1 }, result: { best_cost: Math.min(...msg.costs) } });
        }
      },
      terminate() { this.terminated = true; },
    };
    workers.push(w);
    return w;
  };
  const timer = { setInterval: () => 1, clearInterval: () => {} };
  const engine = createEngine({ createWorker, module: 'MODULE', timer });
  return { engine, workers, told };
}

test('a tuning: every pool worker computes costs, the lead is told them in the order asked, and the pool ends', async () => {
  const { engine, workers, told } = tuningHarness();
  await engine.ready;
  const progress = [];
  const result = await new Promise((done, fail) => {
    engine.tune({ generations: 1 }, { workers: 3, progress: (p) => progress.push(p), done, failed: fail, rejected: fail });
  });
  // In the order asked, though the answers came back in another.
  assert.deepEqual(told.map((g) => g.map(Math.round)), [[3, 1, 2], [13, 11, 12]]);
  assert.equal(Math.round(result.best_cost), 11);
  const pool = workers.slice(1);
  assert.equal(pool.length, 3);
  for (const w of pool) {
    assert.deepEqual(w.sent[0], { type: 'init', module: 'MODULE', lean: true });
    assert.ok(w.sent.some((m) => m.type === 'tune-eval'), 'each worker of the pool computes costs');
    assert.equal(w.terminated, true, 'the pool is closed at the end');
  }
  assert.equal(progress.at(-1).evaluations, 6);
  assert.equal(progress.at(-1).total, 6);
  engine.close();
});

test('a tuning whose spec is refused says so with the field, and a cancel closes the pool', async () => {
  const bad = tuningHarness({ reject: true });
  await bad.engine.ready;
  const refused = await new Promise((done, fail) => bad.engine.tune({ generations: 1 }, { workers: 2, rejected: done, done: fail, failed: fail }));
  assert.deepEqual(refused, { message: 'genes.0.max must be > genes.0.min (2), got 1', field: 'genes.0.max' });
  bad.engine.close();

  const { engine, workers, told } = tuningHarness();
  await engine.ready;
  const t = engine.tune({ generations: 1 }, { workers: 2, done: () => assert.fail('a cancelled tuning does not finish') });
  assert.equal(t.workers, 2);
  t.cancel();
  assert.ok(workers.slice(1).every((w) => w.terminated));
  await new Promise((ok) => setTimeout(ok, 100));
  assert.deepEqual(told, []);
  engine.close();
});

test('lanes split over two workers: the second starts once the first accepts, and the chunks merge', async () => {
  const { engine, workers } = harness({ parallel: true });
  await engine.ready;
  const chunks = [];
  const runs = ['a', 'b', 'c', 'd', 'e'].map((key) => ({ key, config: { key } }));
  const job = engine.run(runs, { chunk: (m) => chunks.push(m), rejected: () => {} });
  const main = workers[0];
  const asked = main.sent.at(-1);
  assert.deepEqual(asked.runs.map((r) => r.key), ['a', 'c', 'e'], 'the charted run and every second lane');
  assert.equal(asked.lanesOnly, false);
  assert.equal(workers.length, 1, 'the second worker waits for the first to accept');
  main.reply({ type: 'chunk', job: job.id, parts: [{ key: 'a' }], skipped: [], progress: 0.5, done: false });
  await Promise.resolve();
  const lanes = workers[1];
  assert.deepEqual(lanes.sent[0], { type: 'init', module: 'MODULE', lean: true });
  const second = lanes.sent.find((m) => m.type === 'run');
  assert.deepEqual(second.runs.map((r) => r.key), ['b', 'd']);
  assert.equal(second.lanesOnly, true, 'no lane of the second worker can reject the job');
  assert.deepEqual(chunks[0].order, ['a', 'b', 'c', 'd', 'e']);
  assert.equal(chunks[0].progress, 0, 'the second half has not started');
  main.reply({ type: 'chunk', job: job.id, parts: [], skipped: [], progress: 1, done: true });
  assert.equal(chunks.at(-1).done, false, 'done only when both halves are');
  lanes.reply({ type: 'chunk', job: second.job, parts: [{ key: 'b' }], skipped: [{ key: 'd', message: 'bad' }], progress: 1, done: true });
  assert.equal(chunks.at(-1).done, true);
  assert.deepEqual(chunks.at(-1).skipped, [{ key: 'd', message: 'bad' }]);
  assert.equal(job.done, true);
});

test('a split run refused by the first worker starts nothing on the second; a cancel reaches both', async () => {
  const { engine, workers } = harness({ parallel: true });
  await engine.ready;
  let refused = null;
  const runs = [{ key: 'a', config: {} }, { key: 'b', config: {} }];
  const bad = engine.run(runs, { chunk: () => {}, rejected: (m) => { refused = m; } });
  workers[0].reply({ type: 'rejected', job: bad.id, message: 'mu must be > 0', field: 'controller.mu' });
  assert.equal(refused.field, 'controller.mu');
  assert.equal(workers.length, 1, 'no second worker for a refused config');
  const job = engine.run(runs, { chunk: () => {}, rejected: () => {} });
  workers[0].reply({ type: 'chunk', job: job.id, parts: [], skipped: [], progress: 0, done: false });
  await Promise.resolve();
  const second = workers[1].sent.find((m) => m.type === 'run');
  job.cancel();
  assert.deepEqual(workers[0].sent.at(-1), { type: 'cancel', job: job.id });
  assert.deepEqual(workers[1].sent.at(-1), { type: 'cancel', job: second.job });
  // Played runs stay on one worker: one advance answers for every lane.
  const played = engine.run(runs, { play: true, chunk: () => {}, rejected: () => {} });
  assert.deepEqual(workers[0].sent.at(-1).runs.map((r) => r.key), ['a', 'b']);
  played.cancel();
});
