// The simulation worker: every run of the page happens here, on the same wasm module as the
// CLI's core, so the main thread only renders. Work is cut into slices of a few milliseconds;
// between slices the worker reads its messages, so a new job replaces the one in flight (the
// latest edit wins) and a cancel stops it at once.
//
// Messages in:  {type: 'init', module, lean}                 (a compiled WebAssembly.Module)
//               {type: 'run', job, runs: [{key, config}], play, lanesOnly}
//                                                            (lanesOnly: no run is the charted
//                                                             one; an invalid one is skipped)
//               {type: 'advance', job, seconds}              (play: advance every run)
//               {type: 'sweep', job, configs}                (a sweep: each config run to its end)
//               {type: 'cancel', job}
//               {type: 'retune', job, runs: [{key, config}]}  (play: a live change of every run)
//               {type: 'call', job, fn, args}                (a pure function of the module:
//                                                              checkGoal, readLesson)
//               tuning messages: see tuning.js
// Messages out: {type: 'ready', presets, schema, tuningSpecs, lessons, labs}
//               {type: 'result', job, value}                 (the answer to a call)
//               {type: 'retuned', job, ok, message, field}   (the answer to a retune)
//               {type: 'rejected', job, message, field}       (the first run's config is invalid;
//                                                              the job in flight goes on)
//               {type: 'chunk', job, parts: [...], skipped, done, more, progress}
//                                                            (more: done, and one more chunk
//                                                             follows with the summaries' best
//                                                             fit, put off to draw the runs first)
//               {type: 'sweep', job, summaries, progress, done}
//               {type: 'failed', job, message}
import { checkGoal, deferFits, initSync, labs, lessons, presets, readLesson, schema, Simulation, tuningSpecs } from '../pkg/smclab.js';
import { handleTuning } from './tuning.js';

const SLICE_MS = 12; // work per slice before the worker reads its messages again
const FIRST_SLICE_MIN_MS = 2; // the least first slice of a run to its end
const MAX_FIRST_STEPS = 200;
// A run to its end posts its first chunk after about two slices (a run done by then is drawn
// once), and later chunks at most every 50 ms a lane: the main thread draws every chunk it
// gets, and one it has drawn fewer of is free to draw the last as soon as it comes (issue 27,
// item 6). A chunk's draw costs about as much again for every lane, so with n lanes a chunk
// every 50 n ms keeps the page's share of one lane's, and on two cores the worker keeps its
// own (dry-to-ice's seven lanes: the main thread busy 455 ms of a 620 ms re-run at 50 ms,
// about 200 ms of 510 at 350 ms; docs/speed.md, ninth round).
const FIRST_POST_MS = 24;
const POST_EVERY_MS = 50;

/** The module's pure functions the page may call. */
const CALLS = { checkGoal, readLesson };

let current = null; // the job in flight: {job, runs, skipped, play} or a sweep

/** Yields to the event loop (a macrotask), so queued messages are handled. */
const channel = new MessageChannel();
const waiting = [];
channel.port1.onmessage = () => waiting.shift()?.();
function yieldNow() {
  return new Promise((ok) => { waiting.push(ok); channel.port2.postMessage(0); });
}

function errorOf(e) {
  return { message: String(e?.message ?? e), field: e?.field ?? '' };
}

/** The rows of every trace of `run` recorded since the last chunk, as transferable columns. */
function partOf(run, transfer) {
  const { sim } = run;
  const traces = [];
  for (let j = 0; j < sim.traceCount(); j++) {
    const names = run.names[j] ??= sim.traceColumns(j);
    const from = run.sent[j] ?? 0;
    const rows = sim.traceRows(j);
    const columns = {};
    if (rows > from) {
      names.forEach((n, i) => {
        const col = sim.traceColumn(j, i, from);
        columns[n] = col;
        transfer.push(col.buffer);
      });
    }
    run.sent[j] = rows;
    traces.push({ names, from, rows, columns });
  }
  return {
    key: run.key,
    traces,
    summary: sim.summary(),
    snapshot: sim.snapshot(),
    info: run.infoSent ? undefined : (run.infoSent = true, sim.info()),
    time: sim.time(),
    tEnd: sim.tEnd(),
    finished: sim.finished(),
  };
}

function post(job) {
  const transfer = [];
  const parts = job.runs.map((r) => partOf(r, transfer));
  const progress = Math.min(...job.runs.map((r) => (r.sim.finished() ? 1 : r.sim.time() / r.sim.tEnd())));
  const done = job.runs.every((r) => r.sim.finished());
  // `more`: the runs are done, and their summaries' best fit follows in one more chunk.
  const more = done && job.runs.some((r) => r.sim.pending());
  self.postMessage({ type: 'chunk', job: job.job, parts, skipped: job.skipped, progress, done, more }, transfer);
}

/** Computes what the ended runs of `job` left their summaries to wait for (a tracking run's
 * best fit, put off so that a run to its end is drawn first); true when a summary changed. */
function complete(job) {
  let changed = false;
  for (const r of job.runs) if (r.sim.finished() && r.sim.complete()) changed = true;
  return changed;
}

function free(job) {
  for (const r of job?.runs ?? []) r.sim.free();
}

/** Steps the unfinished runs of `job` in turn for about `budget` ms; with `seconds` (play),
 * each run is owed that much simulated time and takes at most what it is owed. Returns true
 * when every run did all it was asked. */
function slice(job, budget, seconds) {
  const start = performance.now();
  if (seconds !== undefined) for (const r of job.runs) r.owed = Math.min(r.owed + seconds / r.dt, 1e12);
  const share = budget / (4 * Math.max(1, job.runs.length));
  for (;;) {
    let busy = false;
    for (const r of job.runs) {
      if (r.sim.finished()) continue;
      const want = seconds === undefined ? r.batch : Math.min(r.batch, Math.floor(r.owed));
      if (want < 1) continue;
      if (performance.now() - start >= budget) {
        // Out of time: what is still owed is dropped (the page shows the speed reached).
        for (const q of job.runs) q.owed = Math.min(q.owed, 1);
        return false;
      }
      const t0 = performance.now();
      if (seconds === undefined) r.sim.steps(want);
      else {
        // Playing: what is owed is simulated time (in steps of dt), so an error-controlled
        // run, whose steps are longer than dt, plays at the speed asked too.
        const before = r.sim.time();
        r.sim.advance(want * r.dt);
        r.owed -= (r.sim.time() - before) / r.dt;
      }
      const took = performance.now() - t0;
      // Grow the batch while it takes well under its share of the slice.
      if (took < share / 2) r.batch = Math.min(r.batch * 2, 1 << 22);
      else if (took > share * 2) r.batch = Math.max(1, r.batch >> 1);
      busy = true;
    }
    if (!busy) return true;
  }
}

/** Runs `job` to its end in slices, reading its messages between them, and posts a chunk
 * when the job is done, [`FIRST_POST_MS`] after it arrived (`received`, its set-up included)
 * and then every [`POST_EVERY_MS`] a lane. The first chunk does not come at t = 0: a run that ends
 * within it is drawn once, and the page does not spend a frame drawing an empty run while the
 * worker finishes it. The first slice ends one slice after the job arrived, so that many
 * lanes still show within the first chart's budget. */
async function runToEnd(job, received) {
  let budget = Math.max(FIRST_SLICE_MIN_MS, SLICE_MS - (performance.now() - received));
  let next = received + FIRST_POST_MS;
  for (;;) {
    slice(job, budget);
    budget = SLICE_MS;
    if (current !== job) return;
    const done = job.runs.every((r) => r.sim.finished());
    // A slice's slack: a post due within a millisecond or two goes now, not a slice later.
    const now = performance.now();
    if (done || now >= next - 2) {
      post(job);
      next = now + POST_EVERY_MS * Math.max(1, job.runs.length);
    }
    if (done) {
      // The run is drawn; then the summary's fit, and its chunk again.
      if (complete(job)) post(job);
      return;
    }
    await yieldNow();
    if (current !== job) return;
  }
}

function start(msg) {
  const received = performance.now();
  const runs = [];
  const skipped = [];
  for (const [i, { key, config }] of msg.runs.entries()) {
    try {
      const sim = new Simulation(config);
      runs.push({ key, sim, names: [], sent: [], batch: MAX_FIRST_STEPS, dt: sim.stepSeconds(), owed: 0, infoSent: false });
    } catch (e) {
      if (i === 0 && !msg.lanesOnly) {
        // The charted run's config is invalid: say so and leave the job in flight alone.
        for (const r of runs) r.sim.free();
        self.postMessage({ type: 'rejected', job: msg.job, ...errorOf(e) });
        return;
      }
      skipped.push({ key, ...errorOf(e) });
    }
  }
  free(current);
  current = { job: msg.job, runs, skipped, play: !!msg.play };
  if (current.play) {
    // A played run shows its summary for as long as it plays: its best fit comes first.
    for (const r of runs) r.sim.complete();
    post(current);
  }
  else runToEnd(current, received);
}

/** A live change of the played job's runs (the same lanes, each its new config); a lane
 * that refuses it leaves the job to be replaced by a restart. */
function retune(msg) {
  if (current?.job !== msg.job || !current.play) return { ok: false, message: 'the run is not playing', field: '' };
  const configs = new Map(msg.runs.map((r) => [r.key, r.config]));
  if (configs.size !== current.runs.length || current.runs.some((r) => !configs.has(r.key))) {
    return { ok: false, message: 'the lanes changed', field: '' };
  }
  try {
    for (const r of current.runs) r.sim.retune(configs.get(r.key));
    return { ok: true };
  } catch (e) {
    return { ok: false, ...errorOf(e) };
  }
}

/** Runs each config of a sweep to its end, in slices, and answers with their summaries. */
async function sweep(msg) {
  const job = { job: msg.job, runs: [], sweep: true };
  current = job;
  const summaries = [];
  for (const [k, config] of msg.configs.entries()) {
    let sim;
    try {
      sim = new Simulation(config);
    } catch (e) {
      self.postMessage({ type: 'failed', job: msg.job, ...errorOf(e) });
      current = null;
      return;
    }
    job.runs = [{ sim, batch: MAX_FIRST_STEPS, dt: sim.stepSeconds(), owed: 0 }];
    while (!sim.finished()) {
      slice(job, SLICE_MS);
      const progress = (k + Math.min(1, sim.time() / sim.tEnd())) / msg.configs.length;
      self.postMessage({ type: 'sweep', job: msg.job, summaries, progress, done: false });
      await yieldNow();
      if (current !== job) { sim.free(); return; }
    }
    sim.complete();
    summaries.push(sim.summary());
    sim.free();
    job.runs = [];
  }
  self.postMessage({ type: 'sweep', job: msg.job, summaries, progress: 1, done: true });
  current = null;
}

self.onmessage = ({ data: msg }) => {
  try {
    switch (msg.type) {
      case 'init':
        initSync({ module: msg.module });
        // The page's runs are drawn before a best fit they do not find cached; a pool worker
        // computes costs from whole summaries.
        if (!msg.lean) deferFits(true);
        // A pool worker (`lean`) needs no presets or schema: it only computes costs.
        self.postMessage(msg.lean ? { type: 'ready' } : { type: 'ready', presets: presets(), schema: schema(), tuningSpecs: tuningSpecs(), lessons: lessons(), labs: labs() });
        break;
      case 'run':
        start(msg);
        break;
      case 'advance':
        if (current?.job === msg.job && current.play) {
          slice(current, SLICE_MS, msg.seconds);
          post(current);
        }
        break;
      case 'sweep':
        sweep(msg);
        break;
      case 'retune':
        self.postMessage({ type: 'retuned', job: msg.job, ...retune(msg) });
        break;
      case 'call': {
        const f = Object.hasOwn(CALLS, msg.fn) ? CALLS[msg.fn] : null;
        if (!f) throw new Error(`no function ${String(msg.fn).slice(0, 40)} to call`);
        self.postMessage({ type: 'result', job: msg.job, value: f(...msg.args) });
        break;
      }
      case 'cancel':
        if (current?.job === msg.job) {
          if (!current.sweep) free(current);
          current = null;
        }
        break;
      default:
        handleTuning(msg, (m, transfer) => self.postMessage(m, transfer));
        break;
    }
  } catch (e) {
    self.postMessage({ type: 'failed', job: msg.job, ...errorOf(e) });
  }
};
