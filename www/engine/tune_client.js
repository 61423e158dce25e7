// A tuning on a pool of workers: the first worker asks for a generation and is told its
// costs; every worker (the first too) computes the cost of one individual at a time, the next
// going to whichever is free, so a slow individual does not hold the others. The costs are
// told in the order asked, so the result is the CLI's for the same spec and seed whatever the
// number of workers. The page thread only routes messages.

/** The most workers one tuning starts. */
export const MAX_POOL = 32;

/** The pool's size: `n` (the browser's reported cores by default), 1 to MAX_POOL. */
export function poolSize(n = globalThis.navigator?.hardwareConcurrency) {
  return Math.max(1, Math.min(MAX_POOL, Math.floor(Number(n)) || 1));
}

/**
 * Runs tuning `spec` (a spec object, validated by the wasm module) on `workers` workers.
 * `engine`: `{channel(name), job(ch, hooks), send(ch, job, msg, transfer), closeChannel(name)}`.
 * Hooks: `rejected({message, field})` (the spec is invalid), `progress({evaluations, total,
 * perSecond})` after every cost (the rate since the first generation was asked, after the
 * workers started), `generation(record, result)` after every generation,
 * `done(result)`, `failed(message)`. Returns `{workers, cancel()}`.
 */
export function runTuning(engine, spec, { workers, rejected, progress, generation, done, failed }) {
  const n = poolSize(workers);
  let started = null; // when the first generation was asked: the pool's start-up is not counted
  let over = false;
  let opened = 0;
  let genes = 0;
  let rows = [];
  let costs = [];
  let next = 0;
  let got = 0;
  let evaluations = 0;
  let result = null;
  const generations = Number(spec?.generations) + 1;

  const members = Array.from({ length: n }, (_, k) => {
    const name = `tune-${k}`;
    const ch = engine.channel(name);
    const member = { name, ch, job: null };
    member.job = engine.job(ch, {
      handle: (msg) => receive(member, msg),
      failed: (message) => stop(() => failed?.(message)),
    });
    return member;
  });
  const lead = members[0];
  const send = (m, msg, transfer) => engine.send(m.ch, m.job, msg, transfer);

  function stop(then) {
    if (over) return;
    over = true;
    for (const m of members) engine.closeChannel(m.name);
    then?.();
  }

  function dispatch(m) {
    if (next >= rows.length) return;
    const index = next++;
    send(m, { type: 'tune-eval', index, unit: rows[index] });
  }

  function receive(m, msg) {
    if (over) return;
    switch (msg.type) {
      case 'failed':
        if (opened < n) stop(() => rejected?.({ message: msg.message, field: msg.field ?? '' }));
        else stop(() => failed?.(msg.message));
        break;
      case 'tune-opened':
        genes = msg.genes;
        opened += 1;
        if (opened === n) send(lead, { type: 'tune-ask' });
        break;
      case 'tune-asked':
        if (msg.unit.length === 0) {
          stop(() => done?.(result));
          return;
        }
        started ??= performance.now();
        rows = [];
        for (let i = 0; i < msg.unit.length; i += genes) rows.push(msg.unit.slice(i, i + genes));
        costs = new Array(rows.length);
        next = 0;
        got = 0;
        for (const member of members) dispatch(member);
        break;
      case 'tune-cost': {
        costs[msg.index] = msg.cost;
        got += 1;
        evaluations += 1;
        const seconds = (performance.now() - started) / 1000;
        progress?.({ evaluations, total: rows.length * generations, perSecond: evaluations / Math.max(seconds, 1e-9) });
        if (got === rows.length) send(lead, { type: 'tune-tell', costs });
        else dispatch(m);
        break;
      }
      case 'tune-told':
        result = msg.result;
        generation?.(msg.record, msg.result);
        send(lead, { type: 'tune-ask' });
        break;
      default:
        break;
    }
  }

  for (const m of members) send(m, { type: 'tune-open', spec });
  return { workers: n, cancel: () => stop() };
}
