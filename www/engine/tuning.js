// The worker's side of a tuning (issue 12): each worker of the pool holds its own wasm `Tuner`
// of the same spec and computes the cost of the individuals it is sent; the first worker also
// asks and tells, so the algorithm's state lives in one place and the page only routes
// messages. A cost is one synchronous call (a few simulations), short beside the engine's
// answer budget.
//
// Messages in:  {type: 'tune-open', job, spec}
//               {type: 'tune-ask', job}
//               {type: 'tune-eval', job, index, unit}     (one individual's unit genes)
//               {type: 'tune-tell', job, costs}
//               {type: 'tune-close', job}
// Messages out: {type: 'tune-opened', job, genes}
//               {type: 'tune-asked', job, unit}            (flat rows; empty when done)
//               {type: 'tune-cost', job, index, cost}
//               {type: 'tune-told', job, record, result}
//               {type: 'failed', job, message, field}
import { Tuner } from '../pkg/smclab.js';

let tuner = null;
let tunerJob = null;

function close() {
  tuner?.free();
  tuner = null;
  tunerJob = null;
}

/** Handles a tuning message; false when `msg` is not one. */
export function handleTuning(msg, post) {
  switch (msg.type) {
    case 'tune-open':
      close();
      tuner = new Tuner(msg.spec);
      tunerJob = msg.job;
      post({ type: 'tune-opened', job: msg.job, genes: tuner.genes() });
      return true;
    case 'tune-ask':
    case 'tune-eval':
    case 'tune-tell':
      if (tunerJob !== msg.job) return true; // a message of a tuning already closed
      if (msg.type === 'tune-ask') {
        const unit = tuner.ask();
        post({ type: 'tune-asked', job: msg.job, unit }, [unit.buffer]);
      } else if (msg.type === 'tune-eval') {
        post({ type: 'tune-cost', job: msg.job, index: msg.index, cost: tuner.cost(msg.unit) });
      } else {
        const record = tuner.tell(Float64Array.from(msg.costs));
        post({ type: 'tune-told', job: msg.job, record, result: tuner.result() });
      }
      return true;
    case 'tune-close':
      if (tunerJob === msg.job) close();
      return true;
    default:
      return false;
  }
}
