// The main thread's side of the simulation workers: jobs, their messages, and a watchdog
// that terminates and restarts a worker that stops answering, so no link, preset or
// parameter can freeze the tab. The page has one worker per channel ('main' for the runs,
// 'sweep' for the ABS delay sweep, 'tune-0', 'tune-1', ... for a tuning's pool), each with its
// own instance of the one compiled module. A run of several lanes to its end is split over
// 'main' and 'lanes' when the machine has more than two cores (on two, the second worker
// takes the core the page draws on: frames of 100 ms, for runs 1.2 times faster).
import { runTuning } from './tune_client.js';

/** How long a worker may stay silent while it owes an answer, ms. */
export const ANSWER_BUDGET_MS = 4000;

/**
 * `createWorker()` makes a Worker; `module` is the compiled WebAssembly.Module each worker
 * instantiates. `clock` and `timer` are for tests.
 */
export function createEngine({ createWorker, module, budgetMs = ANSWER_BUDGET_MS, clock = () => performance.now(), timer = globalThis, parallel = (globalThis.navigator?.hardwareConcurrency ?? 1) > 2 }) {
  let nextJob = 1;
  const channels = new Map();
  let readyResolve;
  let readyReject;
  const ready = new Promise((ok, fail) => { readyResolve = ok; readyReject = fail; });

  function channel(name) {
    if (channels.has(name)) return channels.get(name);
    const ch = { name, worker: null, jobs: new Map(), owed: 0, heard: clock(), restarts: 0 };
    spawn(ch);
    channels.set(name, ch);
    return ch;
  }

  function spawn(ch) {
    ch.worker = createWorker();
    ch.worker.onmessage = ({ data }) => receive(ch, data);
    ch.worker.onerror = (ev) => fail(ch, `the simulation worker stopped: ${ev.message ?? ev}`);
    ch.heard = clock();
    ch.owed = 1; // the answer to init
    ch.worker.postMessage({ type: 'init', module, lean: ch.name !== 'main' });
  }

  function receive(ch, msg) {
    ch.heard = clock();
    if (msg.type === 'ready') {
      ch.owed = Math.max(0, ch.owed - 1);
      if (ch.name === 'main') readyResolve({ presets: msg.presets, schema: msg.schema, tuningSpecs: msg.tuningSpecs ?? {}, lessons: msg.lessons ?? [], labs: msg.labs ?? msg.schema });
      return;
    }
    const job = ch.jobs.get(msg.job);
    if (!job) return; // a message of a job cancelled or replaced
    job.handle(msg);
  }

  /** The worker of `ch` did not answer (or died): terminate it, start a fresh one, and tell
   * every job that was waiting. */
  function fail(ch, message) {
    ch.worker.terminate();
    ch.restarts += 1;
    const waiting = [...ch.jobs.values()];
    ch.jobs.clear();
    spawn(ch);
    if (ch.name === 'main' && ch.restarts > 3) readyReject(new Error(message));
    for (const job of waiting) job.fail(message);
  }

  const watch = timer.setInterval(() => {
    for (const ch of channels.values()) {
      const owing = ch.owed > 0 || [...ch.jobs.values()].some((j) => j.owed());
      if (owing && clock() - ch.heard > budgetMs) {
        fail(ch, `the simulation did not answer within ${(budgetMs / 1000).toFixed(0)} s, so it was stopped and the simulator restarted`);
      }
    }
  }, 250);

  function job(ch, hooks) {
    const id = nextJob++;
    const j = {
      id,
      waiting: true, // an answer is owed
      done: false,
      owed() { return this.waiting && !this.done; },
      handle(msg) {
        this.waiting = false;
        hooks.handle(msg, this);
      },
      fail(message) {
        this.done = true;
        hooks.failed?.(message);
      },
      finish() {
        this.done = true;
        ch.jobs.delete(id);
      },
      cancel() {
        if (this.done) return;
        this.finish();
        ch.worker.postMessage({ type: 'cancel', job: id });
      },
    };
    ch.jobs.set(id, j);
    ch.heard = clock();
    return j;
  }

  /**
   * Runs `runs` ([{key, config}]); the first is the charted one. `play`: the runs wait at
   * t = 0 for `advance(seconds)`; else they run to their end in streamed chunks.
   * Hooks: `chunk(msg)`, `rejected({message, field})` (the first config is invalid; the job
   * in flight goes on), `failed(message)`.
   */
  function run(runs, { play = false, chunk, rejected, failed }) {
    if (play || runs.length < 2 || !parallel) return runOn('main', runs, { play, chunk, rejected, failed });
    return runSplit(runs, { chunk, rejected, failed });
  }

  /**
   * A run to its end of two or more lanes on two workers: the charted run and every second
   * lane on 'main', the others on 'lanes', started once 'main' has accepted the charted
   * run's config (so a refused config leaves the job in flight whole on both). The chunks
   * reach `chunk` as one job's: `skipped` of both, `progress` the smaller, `done` when both
   * are, and `order`, the lanes' keys in their order.
   */
  function runSplit(runs, { chunk, rejected, failed }) {
    const order = runs.map((r) => r.key);
    const halves = [runs.filter((_, i) => i % 2 === 0), runs.filter((_, i) => i % 2 === 1)];
    const parts = [{ skipped: [], progress: 0, done: false }, { skipped: [], progress: 0, done: false }];
    let second = null;
    let cancelled = false;
    const deliver = (k, msg) => {
      parts[k] = { skipped: msg.skipped ?? [], progress: msg.progress, done: msg.done };
      chunk({
        ...msg,
        skipped: [...parts[0].skipped, ...parts[1].skipped],
        progress: Math.min(parts[0].progress, parts[1].progress),
        done: parts[0].done && parts[1].done,
        order,
      });
    };
    const fail = (message) => {
      if (cancelled) return;
      cancelled = true;
      first.cancel();
      second?.cancel();
      failed?.(message);
    };
    const first = runOn('main', halves[0], {
      chunk(msg) {
        if (!second && !cancelled) {
          second = runOn('lanes', halves[1], { lanesOnly: true, chunk: (m) => deliver(1, m), rejected: () => {}, failed: fail });
        }
        deliver(0, msg);
      },
      rejected,
      failed: fail,
    });
    return {
      id: first.id,
      cancel() {
        cancelled = true;
        first.cancel();
        second?.cancel();
      },
      get done() { return first.done && !!second?.done; },
      retune: () => Promise.resolve({ ok: false, message: 'the run is not playing', field: '' }),
      advance: () => false,
    };
  }

  /** `run` on the worker of channel `name`; `lanesOnly`: no run is the charted one (an
   * invalid config is skipped, never a rejection of the job). */
  function runOn(name, runs, { play = false, lanesOnly = false, chunk, rejected, failed }) {
    const ch = channel(name);
    const retuned = []; // the live changes waiting for their answers, in order
    const j = job(ch, {
      handle(msg, self) {
        if (msg.type === 'retuned') {
          retuned.shift()?.(msg);
        } else if (msg.type === 'chunk') {
          // Streaming: more chunks come until done (and, with `more`, one after it: the
          // summaries' best fit); while playing, one per advance.
          self.waiting = (!msg.done || !!msg.more) && !play;
          if (msg.done && !msg.more) self.finish();
          chunk(msg);
        } else if (msg.type === 'rejected') {
          self.finish();
          rejected(msg);
        } else if (msg.type === 'failed') {
          self.finish();
          failed?.(msg.message);
        }
      },
      failed,
    });
    ch.worker.postMessage({ type: 'run', job: j.id, runs, play, lanesOnly });
    return {
      id: j.id,
      cancel: () => j.cancel(),
      get done() { return j.done; },
      /** Play: a live change of every run (`runs` as for run(), the same keys); a promise of
       * `{ok, message, field}` (not ok: the change needs a restart, or is invalid). */
      retune(next) {
        if (j.done || !play) return Promise.resolve({ ok: false, message: 'the run is not playing', field: '' });
        return new Promise((ok) => {
          retuned.push(ok);
          j.waiting = true;
          ch.heard = clock();
          ch.worker.postMessage({ type: 'retune', job: j.id, runs: next });
        });
      },
      /** Play: advance every run by `seconds`; false while the last advance is unanswered. */
      advance(seconds) {
        if (j.done || j.waiting) return false;
        j.waiting = true;
        ch.heard = clock();
        ch.worker.postMessage({ type: 'advance', job: j.id, seconds });
        return true;
      },
    };
  }

  /** A sweep: each of `configs` run to its end on a worker of its own. Hooks:
   * `progress(msg)` with `{summaries, progress, done}`, `failed(message)`. */
  function sweep(configs, { progress, failed }) {
    const ch = channel('sweep');
    const j = job(ch, {
      handle(msg, self) {
        self.waiting = !msg.done;
        if (msg.type === 'failed') {
          self.finish();
          failed(msg.message);
          return;
        }
        if (msg.done) self.finish();
        progress(msg);
      },
      failed,
    });
    ch.worker.postMessage({ type: 'sweep', job: j.id, configs });
    return { cancel: () => j.cancel() };
  }

  /** Calls the module's pure function `fn` (`checkGoal`, `readLesson`) in the main worker:
   * a promise of its value, rejected with its named error (`field` set). */
  function call(fn, ...args) {
    return new Promise((ok, fail) => {
      const ch = channel('main');
      const j = job(ch, {
        handle(msg, self) {
          self.finish();
          if (msg.type === 'result') ok(msg.value);
          else fail(Object.assign(new Error(msg.message), { field: msg.field ?? '' }));
        },
        failed: (message) => fail(new Error(message)),
      });
      ch.worker.postMessage({ type: 'call', job: j.id, fn, args });
    });
  }

  /** Terminates the worker of channel `name` (a tuning's pool member); its jobs end. */
  function closeChannel(name) {
    const ch = channels.get(name);
    if (!ch) return;
    for (const j of ch.jobs.values()) j.done = true;
    ch.jobs.clear();
    ch.worker.terminate();
    channels.delete(name);
  }

  /** Sends `msg` for job `j` on `ch`, which then owes an answer. */
  function send(ch, j, msg, transfer = []) {
    j.waiting = true;
    ch.heard = clock();
    ch.worker.postMessage({ ...msg, job: j.id }, transfer);
  }

  function close() {
    timer.clearInterval(watch);
    for (const ch of channels.values()) ch.worker.terminate();
    channels.clear();
  }

  channel('main');
  /** A tuning on a pool of workers (tune_client.js). */
  const tune = (spec, hooks) => runTuning({ channel, job, send, closeChannel }, spec, hooks);

  return { ready, run, sweep, call, tune, close, restarts: () => [...channels.values()].reduce((n, c) => n + c.restarts, 0) };
}
