// The discrete VSS lab (report section 2): the laws overlaid in a phase plane with the
// switching line and the continuous-time runs, sigma_k with its band, u_k with Kotta's bounds.
import { withPath } from '../config_edit.js';
import { buildPanel } from '../params.js';
import { el, fmt, makeChoices, makeToolbar, makeValidation, presetConfig } from '../lab_shell.js';
import { formatState } from '../url_state.js';
import { TraceBuffer } from '../trace_buffer.js';
import { makeChart, PALETTE } from '../charts.js';
import { LAWS, VSS_FIELDS } from './fields.js';
import { makePhasePlane } from './phase_plane.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10];
const COLOURS = Object.fromEntries(LAWS.map(([k], i) => [k, PALETTE[i]]));
const LABELS = Object.fromEntries(LAWS);

export function mountVss(root, { wasm, presets, state }) {
  const list = presets.filter((p) => p.config.lab === 'vss');
  let presetName = list.some((p) => p.name === state.preset) ? state.preset : 'vss-double-integrator-gao';
  let overrides = {};
  let overlay = (state.lanes ?? LAWS.map(([k]) => k)).filter((k) => LABELS[k]);
  let config = null;
  let runs = [];
  let charts = null;
  let playing = false;
  let speed = 1;
  let lastNow = 0;
  let pair = [0, 1];

  const pairSelect = el('select', { id: 'pair', title: 'coordinates of the phase plane' });
  const { presetSelect, playBtn, resetBtn, instantBtn, speedSelect, status, toolbar, description, generalError } =
    makeToolbar({ presets: list, speeds: SPEEDS, extra: [el('label', {}, 'Plane ', pairSelect)] });
  const choices = makeChoices({
    legend: 'Laws overlaid', options: LAWS, colours: COLOURS, selected: overlay,
    onChange: (kinds) => { overlay = kinds; writeUrl(); restart(!playing); },
  });
  const overlayBox = choices.box;

  // Matrices as JSON: A, B (continuous unless "discrete"), and S (empty: from the poles).
  const matrixInput = (id, title) => el('input', { id, type: 'text', spellcheck: false, title, className: 'json' });
  const aInput = matrixInput('matrix-a', 'A as rows, e.g. [[0,1],[0,0]]');
  const bInput = matrixInput('matrix-b', 'B, e.g. [0,1]');
  const sInput = matrixInput('matrix-s', 'S, e.g. [2,1]; empty to place the sliding poles');
  const discreteBox = el('input', { id: 'matrix-discrete', type: 'checkbox', title: 'A and B are already discrete' });
  const matrixError = el('span', { className: 'error', role: 'alert' });
  const row = (label, input) => el('label', { className: 'field wide' }, el('span', { className: 'name', textContent: label }), input);
  const matrixBox = el('fieldset', { id: 'matrices' }, el('legend', { textContent: 'Matrices' }),
    row('A', aInput), row('B', bInput), row('S', sInput),
    el('label', { className: 'lane-choice' }, discreteBox, 'A, B discrete (no ZOH)'), matrixError);
  const panelHost = el('aside', { className: 'panel', id: 'params' });
  const planeHost = el('section', { className: 'charts plane-host' });
  const chartHost = el('section', { className: 'charts', id: 'charts' });
  const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
  const summaryBox = el('section', { className: 'summary-box' }, el('h2', { textContent: 'Summary' }), summaryTable);
  root.append(el('div', { className: 'lab vss' }, toolbar, description, generalError,
    el('div', { className: 'lab-body' }, el('div', { className: 'panel-col' }, overlayBox, matrixBox, panelHost),
      el('div', { className: 'results' }, planeHost, summaryBox, chartHost))));
  const panel = buildPanel(panelHost, VSS_FIELDS, onFieldChange);
  const plane = makePhasePlane(planeHost, onPick);

  function writeUrl() {
    window.history.replaceState(null, '', formatState({ lab: 'vss', preset: presetName, embed: state.embed, overrides, lanes: overlay.join(',') }));
  }

  // A valid candidate becomes the config; an invalid one leaves the last valid run on screen.
  const { showError, accept } = makeValidation({
    wasm, panel, generalError, onAccept: (c) => { config = c; },
  });

  function onFieldChange(path, value) {
    const v = path === 'disturbance.matched' ? value === 'true' || value === true : value;
    if (!accept(withPath(config, path, v), path)) return;
    overrides[path] = v;
    writeUrl();
    restart(!playing);
    panel.refresh(config);
  }

  function showMatrices() {
    aInput.value = JSON.stringify(config.plant.a);
    bInput.value = JSON.stringify(config.plant.b);
    sInput.value = config.surface.s ? JSON.stringify(config.surface.s) : '';
    discreteBox.checked = config.plant.discrete;
  }

  function onMatrices() {
    matrixError.textContent = '';
    let a; let b; let s;
    try {
      a = JSON.parse(aInput.value);
      b = JSON.parse(bInput.value);
      s = sInput.value.trim() === '' ? null : JSON.parse(sInput.value);
    } catch (e) {
      matrixError.textContent = `not valid JSON: ${e.message}`;
      return;
    }
    const n = Array.isArray(a) ? a.length : 0;
    let candidate = withPath(withPath(withPath(config, 'plant.a', a), 'plant.b', b), 'surface.s', s);
    candidate = withPath(candidate, 'plant.discrete', discreteBox.checked);
    // Keep the other fields' sizes in step with n, so a new size is usable at once.
    const fit = (v, len, fill) => Array.from({ length: len }, (_, i) => v[i] ?? fill);
    candidate = withPath(candidate, 'x0', fit(config.x0, n, 0));
    candidate = withPath(candidate, 'surface.sliding_poles', fit(config.surface.sliding_poles, Math.max(0, n - 1), -2));
    candidate = withPath(candidate, 'disturbance.direction', fit(config.disturbance.direction, n, 0));
    if (discreteBox.checked) candidate = withPath(candidate, 'continuous.enabled', false);
    try {
      wasm.validate(candidate);
    } catch (e) {
      matrixError.textContent = e.message;
      return;
    }
    config = candidate;
    for (const path of ['plant.a', 'plant.b', 'surface.s', 'plant.discrete', 'x0', 'surface.sliding_poles', 'disturbance.direction', 'continuous.enabled']) {
      overrides[path] = path.split('.').reduce((o, k) => o[k], config);
    }
    writeUrl();
    panel.refresh(config);
    restart(!playing);
  }
  for (const input of [aInput, bInput, sInput, discreteBox]) input.addEventListener('change', onMatrices);

  function onPick([a, b]) {
    const x0 = [...config.x0];
    x0[pair[0]] = Number(a.toPrecision(4));
    x0[pair[1]] = Number(b.toPrecision(4));
    if (!accept(withPath(config, 'x0', x0), 'x0')) return;
    overrides.x0 = x0;
    writeUrl();
    panel.refresh(config);
    restart(!playing);
  }

  function buildCharts() {
    if (charts) for (const c of charts.all) c.destroy();
    const c = { all: [] };
    const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
    add('sigma', { title: 'σ_k = S x_k with the band', xLabel: 'k', yLabel: 'σ', time: false,
      series: [...runs.map((r) => ({ label: LABELS[r.kind], color: COLOURS[r.kind], width: r.focus ? 2 : 1 })),
        { label: '+band', color: '#999', dash: [4, 4] }, { label: '−band', color: '#999', dash: [4, 4] }] });
    add('u', { title: `u_k of ${LABELS[config.controller.kind]}, u_eq (4) and Kotta's bounds`, xLabel: 'k', yLabel: 'u', time: false,
      series: [{ label: 'u_k', color: COLOURS[config.controller.kind], width: 2 }, { label: 'u_eq', color: '#444', dash: [5, 4] },
        { label: 'Kotta low', color: '#2ca02c', dash: [2, 3] }, { label: 'Kotta high', color: '#2ca02c', dash: [2, 3] }] });
    return c;
  }

  function restart(runToEnd) {
    for (const r of runs) r.sim.free();
    const kinds = overlay.includes(config.controller.kind) ? overlay : [...overlay, config.controller.kind];
    // A law that does not apply to this plant (the sampled ones on a discrete pair) is left
    // out of the overlay, with the reason shown.
    const skipped = [];
    runs = kinds.flatMap((kind) => {
      try {
        const sim = new wasm.Simulation(withPath(config, 'controller.kind', kind));
        return [{ kind, sim, buffer: new TraceBuffer(sim.columns()), focus: kind === config.controller.kind }];
      } catch (e) {
        skipped.push(`${LABELS[kind]} is not overlaid: ${e.message}`);
        return [];
      }
    });
    generalError.textContent = skipped.join(' ');
    const n = config.plant.a.length;
    pairSelect.replaceChildren();
    for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) pairSelect.append(el('option', { value: `${i},${j}`, textContent: `x${i + 1}–x${j + 1}` }));
    if (pair[1] >= n) pair = [0, 1];
    pairSelect.value = pair.join(',');
    pairSelect.disabled = n === 2;
    charts = buildCharts();
    if (runToEnd) for (const r of runs) r.sim.run();
    draw();
  }

  function continuous(sim) {
    if (sim.traceCount() < 2) return null;
    const names = sim.traceColumns(1);
    return Object.fromEntries(names.map((nm, i) => [nm, sim.traceColumn(1, i, 0)]));
  }

  function draw() {
    for (const r of runs) r.buffer.pull(r.sim);
    const [i, j] = pair;
    const xi = `x${i + 1}`;
    const xj = `x${j + 1}`;
    const focus = runs.find((r) => r.focus);
    const lines = runs.map((r) => ({ label: LABELS[r.kind], colour: COLOURS[r.kind], xs: r.buffer.get(xi), ys: r.buffer.get(xj), dots: true }));
    const c = continuous(focus.sim);
    if (c) {
      lines.push({ label: 'continuous u_eq(t) alone', colour: '#8c564b', xs: c[`eq_${xi}`], ys: c[`eq_${xj}`], dash: [6, 4] });
      lines.push({ label: 'continuous u_eq − k sgn σ', colour: '#17becf', xs: c[`sw_${xi}`], ys: c[`sw_${xj}`] });
    }
    plane.draw(lines, focus.sim.summary().surface, pair);
    const k = focus.buffer.get('k');
    const band = focus.buffer.get('band');
    const len = Math.min(...runs.map((r) => r.buffer.length));
    charts.sigma.set([k.subarray(0, len), ...runs.map((r) => r.buffer.get('sigma').subarray(0, len)),
      band.subarray(0, len), band.subarray(0, len).map((v) => -v)]);
    const fb = focus.buffer;
    charts.u.set([fb.get('k'), fb.get('u'), fb.get('u_eq'), fb.get('kotta_lo'), fb.get('kotta_hi')]);
    renderSummary();
    const kNow = Math.max(...runs.map((r) => r.buffer.length)) - 1;
    status.textContent = `k = ${Math.max(0, kNow)} of ${config.steps}${runs.every((r) => r.sim.finished()) ? ' · done' : ''}`;
    playBtn.textContent = playing ? '⏸ Pause' : '▶ Play';
  }

  function renderSummary() {
    const cols = [['reaching_step', 'reaching k'], ['band_halfwidth_measured', 'band (measured)'], ['band_halfwidth_predicted', 'band (Gao)'],
      ['u_chatter_amplitude', 'u chatter'], ['max_abs_u', 'max |u|'], ['sigma_final', 'σ final']];
    const head = el('tr', {}, el('th', { textContent: 'law' }), ...cols.map(([, h]) => el('th', { textContent: h })));
    const rows = runs.map((r) => {
      const s = r.sim.summary();
      const row = el('tr', {}, el('th', { textContent: LABELS[r.kind] }), ...cols.map(([key]) => el('td', { className: 'value', textContent: fmt(s[key]) })));
      row.dataset.key = r.kind;
      return row;
    });
    const s = runs.find((r) => r.focus).sim.summary();
    const cont = el('tr', { className: 'continuous' }, el('th', { textContent: 'continuous (6)-(7)' }),
      el('td', { colSpan: cols.length, textContent: `u_eq(t) alone: σ drift ${fmt(s.sigma_drift)} (σ stays at σ(0) = ${fmt(s.sigma0)}); with −k sgn σ: σ reaches 0 at t = ${fmt(s.reaching_time_s)} s` }));
    cont.dataset.key = 'continuous';
    summaryTable.replaceChildren(head, ...rows, cont);
  }

  function frame(nowMs) {
    if (playing) {
      const realDt = Math.min((nowMs - lastNow) / 1000, 0.1);
      lastNow = nowMs;
      for (const r of runs) if (!r.sim.finished()) r.sim.advance(speed * realDt);
      if (runs.every((r) => r.sim.finished())) playing = false;
      draw();
    }
    requestAnimationFrame(frame);
  }

  function play() {
    if (playing) { playing = false; draw(); return; }
    if (runs.every((r) => r.sim.finished())) restart(false);
    playing = true;
    lastNow = performance.now();
  }

  function loadPreset(name, keep) {
    presetName = name;
    presetSelect.value = name;
    description.textContent = list.find((p) => p.name === name).description;
    ({ config, overrides } = presetConfig({ wasm, list, name, keep, showError }));
    panel.refresh(config);
    showMatrices();
    writeUrl();
    restart(true);
  }

  playBtn.addEventListener('click', play);
  resetBtn.addEventListener('click', () => { playing = false; restart(false); });
  instantBtn.addEventListener('click', () => { playing = false; for (const r of runs) r.sim.run(); draw(); });
  speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
  pairSelect.addEventListener('change', () => { pair = pairSelect.value.split(',').map(Number); draw(); });
  presetSelect.addEventListener('change', () => loadPreset(presetSelect.value, {}));
  window.addEventListener('resize', () => draw());

  loadPreset(presetName, state.overrides);
  requestAnimationFrame(frame);
}
