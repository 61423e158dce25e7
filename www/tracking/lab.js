// The tracking lab (report section 4): parameter panel, real-time player, charts, summary.
import { withPath } from '../config_edit.js';
import { buildPanel } from '../params.js';
import { el, fmt, makeToolbar, makeValidation, presetConfig } from '../lab_shell.js';
import { formatState } from '../url_state.js';
import { TraceBuffer } from '../trace_buffer.js';
import { makeChart, PALETTE } from '../charts.js';
import { TRACKING_FIELDS } from './fields.js';

const SPEEDS = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100];
const WINDOW_S = 2; // seconds of history shown while playing
const FRAME_BUDGET_MS = 14; // simulation time per animation frame at most

const SUMMARY_ROWS = [
  ['max_abs_e_after_0_5s', 'max |e|, t ≥ 0.5 s', 'rad'],
  ['max_abs_e', 'max |e|', 'rad'],
  ['rms_e', 'rms e', 'rad'],
  ['max_abs_u', 'max |u|', ''],
  ['control_energy', '∫u² dt', ''],
  ['max_abs_sigma', 'max |σ|', ''],
  ['envelope_violations', 'envelope violations (31)/(49)', 'samples'],
  ['envelope_min_margin', 'min envelope margin', ''],
  ['diverged_at_s', 'diverged at', 's'],
  ['steps', 'RK4 steps', ''],
];

export function mountTracking(root, { wasm, presets, state }) {
  const list = presets.filter((p) => p.config.lab === 'tracking');
  let presetName = list.some((p) => p.name === state.preset) ? state.preset : list[0].name;
  let overrides = {};
  let config = null;
  let sim = null;
  let buffer = null;
  let charts = null;
  let playing = false;
  let speed = 1;
  let lastNow = 0;
  let effective = 0;
  let lastLearned = 0;

  const { presetSelect, playBtn, resetBtn, instantBtn, speedSelect, status, toolbar, description, generalError } =
    makeToolbar({ presets: list, speeds: SPEEDS });
  const panelHost = el('aside', { className: 'panel', id: 'params' });
  const chartHost = el('section', { className: 'charts', id: 'charts' });
  const summaryTable = el('table', { id: 'summary', className: 'summary' });
  const summaryBox = el('section', { className: 'summary-box' }, el('h2', { textContent: 'Summary' }), summaryTable);
  root.append(el('div', { className: 'lab tracking' }, toolbar, description, generalError,
    el('div', { className: 'lab-body' }, panelHost, el('div', { className: 'results' }, chartHost, summaryBox))));

  const panel = buildPanel(panelHost, TRACKING_FIELDS, onFieldChange);

  function writeUrl() {
    const query = formatState({ lab: 'tracking', preset: presetName, embed: state.embed, overrides });
    window.history.replaceState(null, '', query);
  }

  // A valid candidate becomes the config; an invalid one leaves the last valid run on screen.
  const { showError, clearErrors, accept } = makeValidation({
    wasm, panel, generalError, onAccept: (c) => { config = c; },
  });

  function onFieldChange(path, value) {
    const candidate = withPath(config, path, value);
    if (!accept(candidate, path)) return; // keep the last valid run on screen
    overrides[path] = value;
    writeUrl();
    restart(!playing);
    panel.refresh(config);
  }

  function buildCharts(names) {
    if (charts) for (const c of charts.all) c.destroy();
    const thetaF = names.filter((n) => n.startsWith('theta_f'));
    const thetaG = names.filter((n) => n.startsWith('theta_g'));
    const c = { all: [] };
    const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
    add('x', { title: 'Output x and reference x_d', yLabel: 'rad', series: [{ label: 'x' }, { label: 'x_d', color: '#d62728', dash: [6, 4] }] });
    add('e', { title: 'Tracking error e = x − x_d', yLabel: 'rad', series: [{ label: 'e' }] });
    add('u', { title: 'Control u', yLabel: 'u', series: [{ label: 'u' }] });
    add('sigma', { title: 'σ and the Theorem bound ±√(e^(−2μt)σ(0)² + ε/μ)', yLabel: 'σ',
      series: [{ label: 'σ' }, { label: '+bound', color: '#999', dash: [4, 4] }, { label: '−bound', color: '#999', dash: [4, 4] }] });
    if (thetaF.length) add('thetaF', { title: 'Adaptation parameters θ_f (25)', yLabel: 'θ_f', series: thetaF.map((n, i) => ({ label: n.replace('theta_f', 'θ'), color: PALETTE[i % 12] })) });
    if (thetaG.length) add('thetaG', { title: 'Adaptation parameters θ_g', yLabel: 'θ_g', series: thetaG.map((n, i) => ({ label: n.replace('theta_g', 'θ'), color: PALETTE[i % 12] })) });
    if (thetaF.length) add('learnF', { title: 'Learned f along x′: true f vs θ_fᵀξ', xLabel: 'x′ [rad/s]', yLabel: 'f', time: false,
      series: [{ label: 'true f', color: '#444' }, { label: 'θ_fᵀξ', color: '#1f77b4', width: 2 }] });
    if (thetaG.length) add('learnG', { title: 'Learned g along x′: true g vs θ_gᵀξ', xLabel: 'x′ [rad/s]', yLabel: 'g', time: false,
      series: [{ label: 'true g', color: '#444' }, { label: 'θ_gᵀξ', color: '#2ca02c', width: 2 }] });
    c.thetaFNames = thetaF;
    c.thetaGNames = thetaG;
    return c;
  }

  function restart(runToEnd) {
    if (sim) sim.free();
    sim = new wasm.Simulation(config);
    const names = sim.columns();
    buffer = new TraceBuffer(names);
    charts = buildCharts(names);
    if (runToEnd) sim.run();
    draw(true);
  }

  function draw(force) {
    buffer.pull(sim);
    const t = buffer.get('t');
    const now = sim.time();
    const window = playing ? [Math.max(0, now - WINDOW_S), Math.max(WINDOW_S, now)] : null;
    const bound = buffer.get('bound');
    const upper = bound.map(Math.sqrt);
    const lower = upper.map((v) => -v);
    charts.x.set([t, buffer.get('x'), buffer.get('x_d')], window);
    charts.e.set([t, buffer.get('e')], window);
    charts.u.set([t, buffer.get('u')], window);
    charts.sigma.set([t, buffer.get('sigma'), upper, lower], window);
    if (charts.thetaF) charts.thetaF.set([t, ...charts.thetaFNames.map((n) => buffer.get(n))], window);
    if (charts.thetaG) charts.thetaG.set([t, ...charts.thetaGNames.map((n) => buffer.get(n))], window);
    const nowMs = performance.now();
    if (charts.learnF && (force || !playing || nowMs - lastLearned > 100)) {
      lastLearned = nowMs;
      const c = sim.learnedCurve(121);
      charts.learnF.set([c.xDot, c.fTrue, c.fHat]);
      charts.learnF.plot.setTitle?.(`Learned f along x′ at x = ${c.x.toFixed(3)}: true f vs θ_fᵀξ`);
      if (charts.learnG) charts.learnG.set([c.xDot, c.gTrue, c.gHat]);
    }
    renderSummary(sim.summary());
    renderStatus();
  }

  function renderSummary(s) {
    summaryTable.replaceChildren(...SUMMARY_ROWS.map(([key, label, unit]) => {
      const row = el('tr', {}, el('th', { textContent: label }),
        el('td', { textContent: fmt(s[key]), className: 'value' }), el('td', { textContent: unit, className: 'unit' }));
      row.dataset.key = key;
      return row;
    }));
    const bad = s.diverged_at_s !== null;
    summaryTable.classList.toggle('diverged', bad);
    if (bad) generalError.textContent = `The run diverged at t = ${fmt(s.diverged_at_s)} s (${s.diverged_variable}).`;
  }

  function renderStatus() {
    const t = sim.time();
    const rate = playing ? ` · running at ×${effective.toPrecision(2)}` : '';
    status.textContent = `t = ${t.toFixed(2)} s of ${sim.tEnd()} s${rate}${sim.finished() ? ' · done' : ''}`;
    playBtn.textContent = playing ? '⏸ Pause' : '▶ Play';
  }

  function frame(nowMs) {
    if (playing) {
      const realDt = Math.min((nowMs - lastNow) / 1000, 0.1);
      lastNow = nowMs;
      const start = performance.now();
      const t0 = sim.time();
      const want = speed * realDt;
      const slice = Math.max(want / 8, config.dt);
      let done = 0;
      while (done < want && !sim.finished() && performance.now() - start < FRAME_BUDGET_MS) {
        sim.advance(Math.min(slice, want - done));
        done += slice;
      }
      if (realDt > 0) effective = 0.9 * effective + 0.1 * ((sim.time() - t0) / realDt);
      if (sim.finished()) playing = false;
      draw(false);
    }
    requestAnimationFrame(frame);
  }

  function play() {
    if (playing) {
      playing = false;
      draw(true);
      return;
    }
    if (sim.finished()) restart(false);
    playing = true;
    effective = speed;
    lastNow = performance.now();
    renderStatus();
  }

  function loadPreset(name, keepOverrides) {
    presetName = name;
    presetSelect.value = name;
    description.textContent = list.find((p) => p.name === name).description;
    ({ config, overrides } = presetConfig({ wasm, list, name, keep: keepOverrides, showError }));
    panel.refresh(config);
    writeUrl();
    restart(true);
  }

  playBtn.addEventListener('click', play);
  resetBtn.addEventListener('click', () => { playing = false; restart(false); });
  instantBtn.addEventListener('click', () => { playing = false; sim.run(); draw(true); });
  speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
  presetSelect.addEventListener('change', () => { clearErrors(); loadPreset(presetSelect.value, {}); });

  loadPreset(presetName, state.overrides);
  requestAnimationFrame(frame);
}
