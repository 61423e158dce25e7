// The Tune panel of a lab (issue 12): a tuning spec built from the lab's built-in specs (the
// genes and their bounds, the cost and its weights, the algorithm's settings), run on a pool
// of workers through the engine, with a progress bar, a live chart of the best and mean cost
// per generation, the best genes so far, cancel, and "apply", which loads the best genes into
// the lab and runs them. The spec is validated by the wasm module; its named errors are shown
// beside the entry they name.
import { el } from '../form.js';
import { makeChart } from '../charts.js';
import { poolSize } from '../engine/tune_client.js';
import { specForm } from './spec_form.js';
import { fmt } from '../format.js';

/** Says `text` in the page's status line, its one live region (the Tune panel's own error line
 * is not one). */
const announce = (text) => {
  const line = document.getElementById('config-error');
  if (line) line.textContent = text;
};

/** A cost or a gene: a non-finite one (a run that diverged) as a dash. */
const num = (v) => (Number.isFinite(v) ? fmt(v) : '—');
/** How often the progress bar and the status line are redrawn, ms. */
const PROGRESS_MS = 250;

/** A cost for the log chart: none (a gap) when it is not positive and finite. */
const plotted = (v) => (Number.isFinite(v) && v > 0 ? v : null);

/** The built-in specs whose base is one of `presets` (this lab's), as [name, spec]. */
export function specsOfLab(specs, presets) {
  const names = new Set(presets.map((p) => p.name));
  return Object.entries(specs).filter(([, s]) => typeof s.base === 'string' && names.has(s.base));
}

/** Mounts the panel at the end of `host`; nothing when the lab has no built-in spec. */
export function mountTunePanel(host, { controller, engine, specs, fields }) {
  const mine = specsOfLab(specs, controller.presets);
  if (!mine.length) return null;
  const specSelect = el('select', { id: 'tune-spec', title: 'built-in tuning spec' });
  for (const [name] of mine) specSelect.append(el('option', { value: name, textContent: name }));
  const baseSelect = el('select', { id: 'tune-base', title: 'what the genes are changed on' });
  // At most one worker a core: more would only share the cores and cost each a wasm module.
  const cores = poolSize();
  const workersInput = el('input', { id: 'tune-workers', type: 'number', min: 1, max: cores, step: 1, value: String(cores) });
  const workersNote = el('span', { id: 'tune-workers-note', className: 'hint' });
  const startBtn = el('button', { id: 'tune-start', type: 'button', textContent: 'Start tuning' });
  const applyBtn = el('button', { id: 'tune-apply', type: 'button', textContent: 'Apply the best', disabled: true });
  const bar = el('progress', { id: 'tune-progress', max: 1, value: 0 });
  const status = el('p', { id: 'tune-status', className: 'tune-status', textContent: 'Not started.' });
  const error = el('p', { id: 'tune-error', className: 'general-error' });
  const formHost = el('div', { className: 'tune-form' });
  const chartHost = el('div', { className: 'tune-chart' });
  const best = el('table', { id: 'tune-best', className: 'summary' });
  const box = el('details', { id: 'tune', className: 'tune-box' },
    el('summary', { textContent: 'Tune with a genetic algorithm' }),
    el('p', { className: 'hint', textContent: 'Pick the genes and their bounds, the cost and the algorithm\'s settings; the evaluations run in parallel workers, so the page stays live. "Apply the best" loads the best genes into the lab.' }),
    el('div', { className: 'tune-top' },
      el('label', {}, 'Spec ', specSelect), el('label', {}, 'Base ', baseSelect),
      el('label', { title: `parallel workers, at most one a core (the browser reports ${cores})` }, 'Workers ', workersInput), workersNote,
      startBtn, applyBtn, bar),
    error,
    el('div', { className: 'tune-body' }, formHost, el('div', { className: 'tune-out' }, chartHost, status, best)));
  host.append(box);

  let form = null;
  let chart = null;
  let running = null;
  let result = null;
  let baseName = '';
  let rate = 0; // evaluations per second of the last tuning

  function load(name) {
    const spec = structuredClone(Object.fromEntries(mine)[name]);
    baseName = spec.base;
    baseSelect.replaceChildren(
      el('option', { value: 'preset', textContent: `preset ${spec.base}` }),
      el('option', { value: 'screen', textContent: `the settings on screen (${controller.state.preset}, as edited)` }));
    form = specForm(formHost, spec, fields);
    error.textContent = '';
  }

  function showBest(r) {
    best.replaceChildren();
    if (!r) return;
    for (const [path, value] of Object.entries(r.best_genes ?? {})) {
      best.append(el('tr', {}, el('th', { textContent: path }), el('td', { className: 'value', textContent: num(value) })));
    }
    best.append(el('tr', {}, el('th', { textContent: 'best cost' }), el('td', { className: 'value', textContent: num(r.best_cost) })));
    best.append(el('tr', {}, el('th', { textContent: "the base's cost" }), el('td', { className: 'value', textContent: num(r.base_cost) })));
  }

  function finish(state, text) {
    running = null;
    // For tests and embedding pages: the outcome and the best cost in full.
    box.dataset.state = state;
    box.dataset.bestCost = result ? String(result.best_cost) : '';
    box.dataset.baseCost = result ? String(result.base_cost) : '';
    box.dataset.rate = String(rate);
    startBtn.textContent = 'Start tuning';
    status.textContent = text;
    applyBtn.disabled = !result?.best_genes;
  }

  function start() {
    if (running) {
      running.cancel();
      finish('cancelled', `Cancelled. ${status.textContent}`);
      return;
    }
    error.textContent = '';
    form.clearErrors();
    const spec = form.spec();
    if (spec.error) {
      form.setError(spec.field, spec.error) || (error.textContent = spec.error);
      announce(`Tuning not started: ${spec.error}`);
      return;
    }
    if (baseSelect.value === 'screen') spec.base = controller.state.config;
    const onScreen = baseSelect.value === 'screen' ? { preset: controller.state.preset, overrides: { ...controller.state.overrides } } : null;
    const history = { g: [], best: [], mean: [] };
    chart?.destroy();
    chartHost.replaceChildren();
    chart = makeChart(chartHost, {
      title: 'Cost per generation',
      xLabel: 'generation',
      yLabel: 'cost',
      yLog: true,
      time: false,
      series: [{ label: 'best', width: 2 }, { label: 'mean', dash: [5, 4] }],
    });
    result = null;
    showBest(null);
    applyBtn.disabled = true;
    bar.value = 0;
    box.dataset.state = 'running';
    startBtn.textContent = 'Cancel tuning';
    const asked = poolSize(workersInput.value);
    const workers = Math.min(asked, cores);
    workersInput.value = String(workers);
    workersNote.textContent = asked > workers
      ? `${workers}, not ${asked}: the browser reports ${cores} cores, and more workers would only share them`
      : '';
    status.textContent = `Starting ${workers} workers…`;
    const generations = spec.generations + 1;
    let told = 0;
    rate = 0;
    let latest = null;
    let shown = null;
    const showProgress = () => {
      shown = null;
      if (!latest || box.dataset.state !== 'running') return;
      const { evaluations, total, perSecond, generation } = latest;
      bar.value = evaluations / Math.max(total, 1);
      const left = (total - evaluations) / Math.max(perSecond, 1e-9);
      status.textContent = `Generation ${generation} of ${generations} · ${evaluations} of ${total} evaluations · ${perSecond.toPrecision(3)} evaluations/s on ${workers} workers · about ${left < 1 ? '<1' : left.toFixed(0)} s left`;
    };
    running = engine.tune(spec, {
      workers,
      rejected: ({ message, field }) => {
        if (!form.setError(field, message)) error.textContent = message;
        announce(`Tuning not started: ${message}`);
        finish('rejected', 'The spec was not valid.');
      },
      progress: ({ evaluations, total, perSecond }) => {
        rate = perSecond;
        latest = { evaluations, total, perSecond, generation: Math.min(told + 1, generations) };
        // At most a few times a second: each update costs the page a layout.
        if (!shown) shown = setTimeout(showProgress, PROGRESS_MS);
      },
      generation: (record, r) => {
        told += 1;
        result = { ...r, onScreen };
        history.g.push(record.generation);
        history.best.push(plotted(record.best));
        history.mean.push(plotted(record.mean));
        chart.set([history.g, history.best, history.mean]);
        showBest(r);
        applyBtn.disabled = false;
        box.dataset.generations = String(told);
      },
      done: (r) => {
        result = { ...(r ?? result), onScreen };
        showBest(result);
        bar.value = 1;
        finish('done', `Done: ${told} generations, best cost ${num(result.best_cost)} against the base's ${num(result.base_cost)} (${rate.toPrecision(3)} evaluations/s on ${workers} workers).`);
      },
      failed: (message) => finish('failed', `The tuning stopped: ${message}.`),
    });
  }

  function apply() {
    if (!result?.best_genes) return;
    const keep = result.onScreen ? { ...result.onScreen.overrides, ...result.best_genes } : { ...result.best_genes };
    const preset = result.onScreen ? result.onScreen.preset : baseName;
    controller.loadPreset(preset, keep, `Applied the tuning's best genes (cost ${num(result.best_cost)} against ${num(result.base_cost)}).`);
  }

  specSelect.addEventListener('change', () => load(specSelect.value));
  startBtn.addEventListener('click', start);
  applyBtn.addEventListener('click', apply);
  box.dataset.state = 'idle';
  load(specSelect.value);
  return { box, cancel: () => running?.cancel() };
}
