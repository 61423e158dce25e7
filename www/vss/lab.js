// The discrete VSS lab (report section 2): the laws overlaid in a phase plane with the
// switching line and the continuous-time runs, sigma_k with its band, u_k with Kotta's bounds.
// The page shell owns the presets, panel (A, B and S as JSON fields), player and URL.
import { colour } from '../theme.js';
import { withPath } from '../config_edit.js';
import { el } from '../form.js';
import { fmt } from '../format.js';
import { makeChart } from '../charts.js';
import { makePhasePlane } from './phase_plane.js';
import { pinned } from '../pins.js';
import theory from './theory.js';

const MATRIX_PATHS = ['plant.a', 'plant.b', 'surface.s', 'plant.discrete'];
const SIZED = ['x0', 'surface.sliding_poles', 'disturbance.direction', 'continuous.enabled'];

export const vssLab = {
  name: 'vss',
  theory,
  defaultPreset: 'vss-double-integrator-gao',
  speeds: [0.1, 0.25, 0.5, 1, 2, 5, 10],
  choices: { legend: 'Laws overlaid', field: 'controller.kind', defaults: ['equivalent', 'gao', 'sampled_sign', 'sampled_sat'] },

  /** A new A, B or S keeps the other fields' sizes in step with n, so it is usable at once. */
  adjust(candidate, path) {
    if (!MATRIX_PATHS.includes(path) || !Array.isArray(candidate.plant.a)) return candidate;
    const n = candidate.plant.a.length;
    // Inputs: B's columns when it is a matrix (rows of m), one when it is a vector.
    const b = candidate.plant.b;
    const m = Array.isArray(b) && Array.isArray(b[0]) ? b[0].length : 1;
    const fit = (v, len, fill) => Array.from({ length: len }, (_, i) => (Array.isArray(v) ? v[i] : undefined) ?? fill);
    let c = withPath(candidate, 'x0', fit(candidate.x0, n, 0));
    c = withPath(c, 'surface.sliding_poles', fit(candidate.surface.sliding_poles, Math.max(0, n - m), -2));
    c = withPath(c, 'disturbance.direction', fit(candidate.disturbance.direction, n, 0));
    if (c.plant.discrete) c = withPath(c, 'continuous.enabled', false);
    return c;
  },
  adjusted: (path) => (MATRIX_PATHS.includes(path) ? SIZED : []),
  /** A compared law runs without the continuous companion (6)-(7): it does not depend on the
   * discrete law, and the page draws and tabulates the charted law's alone. Each law's copy
   * was most of a re-run (two RK4 runs of 20 substeps a period, and their traces posted). */
  lane: (config) => (config.continuous?.enabled ? withPath(config, 'continuous.enabled', false) : config),

  mount({ results, extra, controller, colours, options }) {
    const label = Object.fromEntries(options.map((o) => [o.value, o.label]));
    const pairSelect = el('select', { id: 'pair', title: 'coordinates of the phase plane' });
    extra.append(el('label', {}, 'Plane ', pairSelect));
    const planeHost = el('section', { className: 'charts plane-host' });
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
    results.append(planeHost, el('section', { className: 'summary-box', tabIndex: 0, ariaLabel: 'summary' }, el('h2', { textContent: 'Summary' }), summaryTable), chartHost);
    let pair = [0, 1];
    let charts = null;
    let built = '';
    let last = null;
    const plane = makePhasePlane(planeHost, ([a, b]) => {
      const x0 = [...controller.state.config.x0];
      x0[pair[0]] = Number(a.toPrecision(4));
      x0[pair[1]] = Number(b.toPrecision(4));
      controller.edit('x0', x0);
    });
    pairSelect.addEventListener('change', () => {
      pair = pairSelect.value.split(',').map(Number);
      if (last) draw(last);
    });

    function build(runs, config, m) {
      if (charts) for (const c of charts.all) c.destroy();
      const c = { all: [] };
      const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
      // With m inputs: one σ_i per law and component, σ_1 solid, σ_2 dashed, ...
      const comp = (i) => (m === 1 ? '' : ` σ${i + 1}`);
      const dashes = [undefined, [6, 3], [2, 2], [8, 2, 2, 2]];
      add('sigma', { title: m === 1 ? 'σ_k = S x_k with the band' : `σ_k = S x_k (${m} components, one per input) with the band`, xLabel: 'k', yLabel: 'σ', time: false,
        series: [...runs.flatMap((r, j) => Array.from({ length: m }, (_, i) => ({ label: `${label[r.key]}${comp(i)}`, color: colours[r.key], width: j === 0 ? 2 : 1, dash: dashes[i] }))),
          { label: '+band', color: colour('muted'), dash: [4, 4] }, { label: '−band', color: colour('muted'), dash: [4, 4] }] });
      const of = config.controller.kind === 'equivalent' ? 'u_k = u_eq (4)' : `u_k of ${label[config.controller.kind]}, u_eq (4)`;
      const uTitle = m === 1 ? `${of} and Kotta's bounds` : `${of} and Kotta's bounds, per input (the box around |S B (u − u_eq)| < |σ|)`;
      const sub = (i) => (m === 1 ? '' : `${i + 1}`);
      add('u', { title: uTitle, xLabel: 'k', yLabel: 'u', time: false,
        series: Array.from({ length: m }, (_, i) => [{ label: `u${sub(i)}_k`, color: colours[config.controller.kind], width: 2, dash: dashes[i] }, { label: `u_eq${sub(i)}`, color: colour('fg'), dash: [5, 4] },
          { label: `Kotta low${sub(i)}`, color: '#2ca02c', dash: [2, 3] }, { label: `Kotta high${sub(i)}`, color: '#2ca02c', dash: [2, 3] }]).flat() });
      charts = c;
    }

    function pairs(n) {
      const key = String(n);
      if (pairSelect.dataset.n === key) return;
      pairSelect.dataset.n = key;
      pairSelect.replaceChildren();
      for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) pairSelect.append(el('option', { value: `${i},${j}`, textContent: `x${i + 1}–x${j + 1}` }));
      if (pair[1] >= n) pair = [0, 1];
      pairSelect.value = pair.join(',');
      pairSelect.disabled = n === 2;
    }

    /** The continuous companion's row: what it found, why it was left out, or nothing when off. */
    function continuousRow(s, span) {
      let text;
      if (s.continuous_left_out) text = `left out: ${s.continuous_left_out}; the discrete laws run`;
      else if (!s.continuous_outcome) return null;
      else {
        const o = s.continuous_outcome;
        const end = o.status === 'diverged' ? ` · diverged at t = ${fmt(o.at_s)} s (${o.variable}); the discrete laws go on` : '';
        text = `u_eq(t) alone: σ drift ${fmt(s.sigma_drift)} from σ(0) = ${fmt(s.sigma0)}; with −k sgn σ: σ reaches 0 at t = ${fmt(s.reaching_time_s)} s${end}`;
      }
      const row = el('tr', { className: 'continuous' }, el('th', { textContent: 'continuous (6)-(7)' }), el('td', { colSpan: span, textContent: text }));
      row.dataset.key = 'continuous';
      return row;
    }

    function renderSummary(runs, pins = []) {
      const cols = [['reaching_step', 'reaching k'], ['band_halfwidth_measured', 'band (measured)'], ['band_halfwidth_predicted', 'band (Gao)'],
        ['u_chatter_amplitude', 'u chatter'], ['max_abs_u', 'max |u|'], ['sigma_final', 'σ final']];
      const head = el('tr', {}, el('th', { textContent: 'law' }), ...cols.map(([, h]) => el('th', { textContent: h })));
      const rows = runs.map((r) => {
        const row = el('tr', {}, el('th', { textContent: label[r.key] }), ...cols.map(([key]) => el('td', { className: 'value', textContent: fmt(r.summary[key]) })));
        row.dataset.key = r.key;
        return row;
      });
      // A row per kept run (its charted law).
      for (const p of pins) {
        const row = el('tr', { className: 'kept' }, el('th', { textContent: `kept ${p.n} (${label[p.key] ?? p.key})` }),
          ...cols.map(([key]) => el('td', { className: 'value', textContent: fmt(p.summary[key]) })));
        row.dataset.key = p.id;
        rows.push(row);
      }
      const cont = continuousRow(runs[0].summary, cols.length);
      summaryTable.replaceChildren(head, ...rows, ...(cont ? [cont] : []));
      const s = runs[0].summary;
      const note = `Key metric (${label[runs[0].key] ?? runs[0].key}): the band half-width ${fmt(s.band_halfwidth_measured)} measured, ${fmt(s.band_halfwidth_predicted)} by Gao; reached at k = ${fmt(s.reaching_step)}.`;
      for (const c of charts?.all ?? []) c.setNote?.(note);
    }

    function draw(state) {
      const runs = state.runs;
      const focus = runs[0];
      const config = state.config;
      const m = focus.summary.inputs ?? 1;
      const surface = m === 1 ? [focus.summary.surface] : focus.summary.surface;
      const n = surface[0].length;
      pairs(n);
      const shape = `${runs.map((r) => r.key).join(',')}|${config.controller.kind}|${m}`;
      if (shape !== built) {
        build(runs, config, m);
        built = shape;
      }
      const names = (name) => (m === 1 ? [name] : Array.from({ length: m }, (_, i) => `${name}${i + 1}`));
      const [i, j] = pair;
      const xi = `x${i + 1}`;
      const xj = `x${j + 1}`;
      const lines = runs.map((r) => ({ label: label[r.key], colour: colours[r.key], xs: r.buffers[0].get(xi), ys: r.buffers[0].get(xj), dots: true }));
      const c = focus.buffers[1];
      if (c) {
        lines.push({ label: 'continuous u_eq(t) alone', colour: '#8c564b', xs: c.get(`eq_${xi}`), ys: c.get(`eq_${xj}`), dash: [6, 4] });
        lines.push({ label: 'continuous u_eq − k sgn σ', colour: '#17becf', xs: c.get(`sw_${xi}`), ys: c.get(`sw_${xj}`) });
      }
      // The kept runs in the plane, faded (a kept run of another size has no such pair).
      for (const p of state.pins) {
        const pb = p.buffers[0];
        if (pb.has(xi) && pb.has(xj)) lines.push({ label: `kept ${p.n}`, colour: p.colour, xs: pb.get(xi), ys: pb.get(xj), dash: p.dash, faded: true });
      }
      plane.draw(lines, surface, pair);
      const fb = focus.buffers[0];
      const band = fb.get('band');
      const len = Math.min(...runs.map((r) => r.buffers[0].length));
      // A kept run shows its first component (a kept run of one input has only that).
      const first = (x, name) => x.get(name) ?? x.get(`${name}1`);
      charts.sigma.set([fb.get('k').subarray(0, len), ...runs.flatMap((r) => names('sigma').map((c) => r.buffers[0].get(c).subarray(0, len))),
        band.subarray(0, len), band.subarray(0, len).map((v) => -v)], null, pinned(state, 'sigma', (x) => [x.get('k'), first(x, 'sigma')]));
      const perInput = Array.from({ length: m }, (_, i) => ['u', 'u_eq', 'kotta_lo', 'kotta_hi'].map((c) => fb.get(names(c)[i]))).flat();
      charts.u.set([fb.get('k'), ...perInput], null, pinned(state, 'u', (x) => [x.get('k'), first(x, 'u')]));
      renderSummary(runs, state.pins);
    }

    return {
      // The charts are rebuilt when their shape (the laws, the law charted, the inputs) changes,
      // not at every run: a uPlot built afresh costs the page's layout and commit more than
      // its drawing.
      reset() {},
      render(state) {
        if (!state.runs.length) return;
        last = state;
        draw(state);
      },
      status(state) {
        const runs = state.runs;
        if (!runs.length) return '';
        const k = Math.max(...runs.map((r) => r.buffers[0].length)) - 1;
        const o = runs[0].summary.outcome;
        const end = o?.status === 'diverged' ? ` · diverged at k = ${Math.round(o.at_s / state.config.period)} (${o.variable})` : runs.every((r) => r.finished) ? ' · done' : '';
        return `k = ${Math.max(0, k)} of ${state.config.steps}${end}`;
      },
    };
  },
};
