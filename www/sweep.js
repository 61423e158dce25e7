// A sweep on the page: several sets of runs (a lane's delays, the epsilons' scales) run one
// after another on the sweep worker, with the progress on the button and a second click to
// cancel. The labs use it for their own sweeps and draw the results.

/** `button` starts and cancels; `idle` is its text at rest. */
export function makeSweepRunner(engine, button, idle) {
  let cancel = null;
  button.textContent = idle;

  /** One set of configurations: the summaries, `{failed}`, or undefined when cancelled. */
  function runOne(item) {
    return new Promise((done) => {
      const job = engine.sweep(item.configs, {
        progress: (msg) => {
          button.textContent = `Sweeping ${item.label}… ${Math.round(100 * msg.progress)} % (click to cancel)`;
          if (msg.done) done(msg.summaries);
        },
        failed: (message) => done({ failed: message }),
      });
      cancel = () => { job.cancel(); done(undefined); };
    });
  }

  /** Runs `items` ([{label, configs}]) in turn; `[{label, summaries | failed}]`, or null when
   * cancelled. A click while a sweep runs cancels it. */
  async function run(items) {
    if (cancel) {
      cancel();
      return null;
    }
    const out = [];
    for (const item of items) {
      const r = await runOne(item);
      if (r === undefined) {
        out.length = 0;
        break;
      }
      out.push(r.failed ? { label: item.label, failed: r.failed } : { label: item.label, summaries: r });
    }
    const cancelled = out.length === 0 && items.length > 0;
    cancel = null;
    button.textContent = idle;
    return cancelled ? null : out;
  }

  return { run, busy: () => cancel !== null, cancel: () => cancel?.() };
}
