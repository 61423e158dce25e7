// The ABS lab (report section 3): several controllers braking at once in parallel lanes on
// the same road, the charted lane's signals, the mu-slip operating point and a delay sweep.
import { withPath } from '../config_edit.js';
import { buildPanel } from '../params.js';
import { el, fmt, makeChoices, makeToolbar, makeValidation, presetConfig } from '../lab_shell.js';
import { formatState } from '../url_state.js';
import { TraceBuffer } from '../trace_buffer.js';
import { makeChart, PALETTE } from '../charts.js';
import { ABS_FIELDS, CONTROLLERS, SURFACES } from './fields.js';
import { makeRoadView } from './road_view.js';
import { makeMuSlipView } from './mu_slip_view.js';

const SPEEDS = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50];
const FRAME_BUDGET_MS = 14;
const DEFAULT_LANES = ['none', 'bang_bang', 'fuzzy', 'sliding_mode', 'surface_id'];
const LANE_COLOURS = Object.fromEntries(CONTROLLERS.map(([k], i) => [k, PALETTE[i % PALETTE.length]]));
const LABELS = Object.fromEntries(CONTROLLERS);
const DELAYS_MS = [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50];
const FUZZY_LABELS = ['NB', 'NS', 'ZE', 'PS', 'PB'];

export function mountAbs(root, { wasm, presets, state }) {
  const list = presets.filter((p) => p.config.lab === 'abs');
  let presetName = list.some((p) => p.name === state.preset) ? state.preset : 'abs-dry-smc';
  let overrides = {};
  let laneKinds = (state.lanes ?? DEFAULT_LANES).filter((k) => LABELS[k]);
  let config = null;
  let road = null;
  let lanes = [];
  let charts = null;
  let playing = false;
  let speed = 1;
  let lastNow = 0;

  const { presetSelect, playBtn, resetBtn, instantBtn, speedSelect, status, toolbar, description, generalError } =
    makeToolbar({ presets: list, speeds: SPEEDS });
  const choices = makeChoices({
    legend: 'Lanes', options: CONTROLLERS, colours: LANE_COLOURS, selected: laneKinds,
    onChange: (kinds) => { laneKinds = kinds; writeUrl(); restart(!playing); },
  });
  const lanePicker = choices.box;

  // Second road segment (a split road), outside the generic panel.
  const splitSurface = el('select', { id: 'split-surface' });
  splitSurface.append(el('option', { value: '', textContent: 'none' }));
  for (const [v, t] of SURFACES.filter(([v]) => v !== 'table')) splitSurface.append(el('option', { value: v, textContent: t }));
  const splitFrom = el('input', { id: 'split-from', type: 'text', inputMode: 'decimal', value: '15' });
  const roadBox = el('fieldset', {}, el('legend', { textContent: 'Road change' }),
    el('label', { className: 'field' }, el('span', { className: 'name', textContent: 'then' }), splitSurface, el('span', { className: 'unit' })),
    el('label', { className: 'field' }, el('span', { className: 'name', textContent: 'from' }), splitFrom, el('span', { className: 'unit', textContent: 'm' })));

  const panelHost = el('aside', { className: 'panel', id: 'params' });
  const ruleBox = el('details', { className: 'rules', id: 'fuzzy-rules', open: true });
  const roadHost = el('section', { className: 'road-box' });
  const chartHost = el('section', { className: 'charts', id: 'charts' });
  const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
  const sweepBtn = el('button', { id: 'sweep', type: 'button', textContent: 'Sweep delay 0–50 ms' });
  const sweepHost = el('section', { className: 'charts sweep', id: 'sweep-chart' });
  const summaryBox = el('section', { className: 'summary-box' }, el('h2', { textContent: 'Stopping distances' }), summaryTable);
  root.append(el('div', { className: 'lab abs' }, toolbar, description, generalError,
    el('div', { className: 'lab-body' }, el('div', { className: 'panel-col' }, lanePicker, panelHost, ruleBox),
      el('div', { className: 'results' }, roadHost, summaryBox, chartHost,
        el('div', { className: 'toolbar' }, sweepBtn), sweepHost))));
  panelHost.append(roadBox);
  const panel = buildPanel(panelHost, ABS_FIELDS, onFieldChange);
  const roadView = makeRoadView(roadHost);

  function writeUrl() {
    const query = formatState({ lab: 'abs', preset: presetName, embed: state.embed, overrides, lanes: laneKinds.join(',') });
    window.history.replaceState(null, '', query);
  }

  // A valid candidate becomes the config; an invalid one leaves the last valid run on screen.
  const { showError, clearErrors, accept } = makeValidation({
    wasm, panel, generalError, onAccept: (c) => { config = c; },
  });

  function onFieldChange(path, value) {
    let candidate = withPath(config, path, value);
    if (path === 'road.0.surface' && value === 'table' && !(candidate.road[0].table ?? []).length) {
      candidate = withPath(candidate, 'road.0.table', [[0, 0], [0.15, 0.9], [1, 0.7]]);
    }
    if (!accept(candidate, path)) return;
    overrides[path] = value;
    writeUrl();
    restart(!playing);
    panel.refresh(config);
  }

  function onSplitChange() {
    const surface = splitSurface.value;
    const from = Number(splitFrom.value);
    const roadCfg = surface ? [config.road[0], { from_m: from, surface }] : [config.road[0]];
    if (!accept(withPath(config, 'road', roadCfg), 'road')) return;
    overrides.road = roadCfg;
    writeUrl();
    restart(!playing);
  }
  splitSurface.addEventListener('change', onSplitChange);
  splitFrom.addEventListener('change', onSplitChange);

  function renderRules() {
    const c = config.controller;
    const fuzzy = c.kind === 'fuzzy' || laneKinds.includes('fuzzy') || (c.kind === 'surface_id' && c.id_inner === 'fuzzy');
    ruleBox.hidden = !fuzzy;
    if (!fuzzy) return;
    const head = el('tr', {}, el('th', { textContent: 'e \\ ė' }), ...FUZZY_LABELS.map((l) => el('th', { textContent: l })));
    const rows = c.fuzzy_table.map((row, i) => el('tr', {}, el('th', { textContent: FUZZY_LABELS[i] }),
      ...row.map((v) => {
        const td = el('td', { textContent: v.toFixed(1) });
        td.style.background = v > 0 ? `rgba(31,95,168,${0.15 + 0.5 * v})` : v < 0 ? `rgba(180,35,24,${0.15 - 0.5 * v})` : '#fff';
        return td;
      })));
    ruleBox.replaceChildren(el('summary', { textContent: 'Fuzzy rule table (Ṗ / Ṗmax)' }),
      el('p', { className: 'hint', textContent: 'Rows: slip error e = λ − λ*; columns: slip rate. + applies, − releases.' }),
      el('table', { className: 'rule-table' }, head, ...rows));
  }

  function buildCharts(names) {
    if (charts) for (const c of charts.all) c.destroy?.();
    chartHost.replaceChildren();
    const wheels = names.filter((n) => n.endsWith('_slip')).map((n) => n.slice(0, -5));
    const c = { all: [], wheels };
    const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
    add('speed', { title: 'Vehicle speed v and wheel speeds ωR', yLabel: 'm/s',
      series: [{ label: 'v', color: '#1b1f24', width: 2 }, ...wheels.map((w, i) => ({ label: `${w} ωR`, color: PALETTE[i] }))] });
    add('slip', { title: 'Slip λ (8) against its target λ*', yLabel: 'λ',
      series: wheels.flatMap((w, i) => [{ label: `${w} λ`, color: PALETTE[i] }, { label: `${w} λ*`, color: PALETTE[i], dash: [5, 4] }]) });
    add('pressure', { title: 'Brake pressure P', yLabel: 'bar', series: wheels.map((w, i) => ({ label: `${w} P`, color: PALETTE[i] })) });
    c.mu = makeMuSlipView(chartHost);
    return c;
  }

  function laneConfig(kind) {
    return withPath(config, 'controller.kind', kind);
  }

  function restart(runToEnd) {
    for (const l of lanes) l.sim.free();
    const kinds = laneKinds.includes(config.controller.kind) ? laneKinds : [...laneKinds, config.controller.kind];
    road = wasm.absRoad(config);
    // A lane whose law rejects the shared settings is left out, with the reason shown.
    const skipped = [];
    lanes = kinds.flatMap((kind) => {
      try {
        const sim = new wasm.Simulation(laneConfig(kind));
        return [{ kind, sim, buffer: new TraceBuffer(sim.columns()), skids: [], scanned: 0, focus: kind === config.controller.kind }];
      } catch (e) {
        skipped.push(`${LABELS[kind]} lane left out: ${e.message}`);
        return [];
      }
    });
    generalError.textContent = skipped.join(' ');
    roadView.reset();
    charts = buildCharts(lanes[0].buffer.names);
    renderRules();
    if (runToEnd) for (const l of lanes) l.sim.run();
    draw();
  }

  function updateSkids(lane) {
    const b = lane.buffer;
    const x = b.get('x');
    const slips = b.matching('').filter((n) => n.endsWith('_slip')).map((n) => b.get(n));
    for (let i = lane.scanned; i < b.length; i++) {
      const locked = slips.some((s) => s[i] >= 0.99);
      const last = lane.skids[lane.skids.length - 1];
      if (locked) {
        if (last && last.open) last[1] = x[i];
        else lane.skids.push(Object.assign([x[i], x[i]], { open: true }));
      } else if (last) last.open = false;
    }
    lane.scanned = b.length;
  }

  function draw() {
    for (const l of lanes) {
      l.buffer.pull(l.sim);
      updateSkids(l);
    }
    const view = lanes.map((l) => {
      const [x] = l.sim.positionSpeed();
      const s = l.sim.summary();
      return { label: LABELS[l.kind], colour: LANE_COLOURS[l.kind], x, stop: l.sim.finished() && s.stopped ? s.stopping_distance_m : null, skids: l.skids };
    });
    roadView.draw(view, road);
    const focus = lanes.find((l) => l.focus);
    const b = focus.buffer;
    const t = b.get('t');
    charts.speed.set([t, b.get('v'), ...charts.wheels.map((w) => b.get(`${w}_omega_r`))]);
    charts.slip.set([t, ...charts.wheels.flatMap((w) => [b.get(`${w}_slip`), b.get(`${w}_target`)])]);
    charts.pressure.set([t, ...charts.wheels.map((w) => b.get(`${w}_pressure`))]);
    const n = b.length;
    const seg = n ? b.get('segment')[n - 1] : 0;
    const w0 = charts.wheels[0];
    const slip = b.get(`${w0}_slip`);
    const mu = b.get(`${w0}_mu`);
    const trail = [];
    for (let i = Math.max(0, n - 150); i < n; i++) trail.push([slip[i], mu[i]]);
    charts.mu.draw(road.segments[seg] ?? road.segments[0], trail);
    renderSummary();
    renderStatus();
  }

  function renderSummary() {
    const head = el('tr', {}, ...['lane', 'distance', 'ratio to ideal', 'time', 'lock time', 'cycles', 'μ used'].map((h) => el('th', { textContent: h })));
    const rows = lanes.map((l) => {
      const s = l.sim.summary();
      const done = l.sim.finished();
      const row = el('tr', {}, el('th', { textContent: LABELS[l.kind] }),
        el('td', { className: 'value distance', textContent: done ? `${fmt(s.stopping_distance_m)} m` : '…' }),
        el('td', { className: 'value', textContent: done ? fmt(s.ratio_to_ideal, 3) : '…' }),
        el('td', { className: 'value', textContent: `${fmt(s.stopping_time_s, 3)} s` }),
        el('td', { className: 'value', textContent: s.lock_time_s === null ? '—' : `${fmt(s.lock_time_s, 3)} s` }),
        el('td', { className: 'value', textContent: fmt(s.abs_cycles) }),
        el('td', { className: 'value', textContent: fmt(s.mean_mu_utilisation, 3) }));
      row.dataset.key = l.kind;
      return row;
    });
    summaryTable.replaceChildren(head, ...rows);
  }

  function renderStatus() {
    const t = Math.max(...lanes.map((l) => l.sim.time()));
    const done = lanes.every((l) => l.sim.finished());
    status.textContent = `t = ${t.toFixed(2)} s · ideal ${road.ideal_distance_m.toFixed(1)} m${done ? ' · done' : ''}`;
    playBtn.textContent = playing ? '⏸ Pause' : '▶ Play';
  }

  function frame(nowMs) {
    if (playing) {
      const realDt = Math.min((nowMs - lastNow) / 1000, 0.1);
      lastNow = nowMs;
      const start = performance.now();
      const want = speed * realDt;
      for (const l of lanes) {
        if (!l.sim.finished() && performance.now() - start < FRAME_BUDGET_MS) l.sim.advance(want);
      }
      if (lanes.every((l) => l.sim.finished())) playing = false;
      draw();
    }
    requestAnimationFrame(frame);
  }

  function play() {
    if (playing) {
      playing = false;
      renderStatus();
      return;
    }
    if (lanes.every((l) => l.sim.finished())) restart(false);
    playing = true;
    lastNow = performance.now();
    renderStatus();
  }

  async function sweep() {
    sweepBtn.disabled = true;
    sweepHost.replaceChildren();
    const delays = DELAYS_MS.map((d) => d / 1000);
    const series = [];
    const data = [Float64Array.from(DELAYS_MS)];
    for (const l of lanes) {
      sweepBtn.textContent = `Sweeping ${LABELS[l.kind]}…`;
      await new Promise((ok) => setTimeout(ok, 0));
      try {
        data.push(wasm.absDelaySweep(laneConfig(l.kind), delays));
        series.push({ label: LABELS[l.kind], color: LANE_COLOURS[l.kind], width: 2 });
      } catch (e) {
        generalError.textContent = e.message;
      }
    }
    const chart = makeChart(sweepHost, { title: 'Stopping distance against transport delay T_d', xLabel: 'T_d [ms]', yLabel: 'm', series, time: false, height: 230 });
    chart.set(data);
    sweepBtn.textContent = 'Sweep delay 0–50 ms';
    sweepBtn.disabled = false;
  }

  function loadPreset(name, keepOverrides) {
    presetName = name;
    presetSelect.value = name;
    description.textContent = list.find((p) => p.name === name).description;
    ({ config, overrides } = presetConfig({ wasm, list, name, keep: keepOverrides, showError }));
    splitSurface.value = config.road[1]?.surface ?? '';
    if (config.road[1]) splitFrom.value = String(config.road[1].from_m);
    if (config.controller.kind === 'bang_bang' && name.startsWith('mathworks')) laneKinds = ['none', 'bang_bang'];
    choices.set(laneKinds);
    panel.refresh(config);
    writeUrl();
    restart(true);
  }

  playBtn.addEventListener('click', play);
  resetBtn.addEventListener('click', () => { playing = false; restart(false); });
  instantBtn.addEventListener('click', () => { playing = false; for (const l of lanes) l.sim.run(); draw(); });
  speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
  presetSelect.addEventListener('change', () => { clearErrors(); loadPreset(presetSelect.value, {}); });
  sweepBtn.addEventListener('click', sweep);
  window.addEventListener('resize', () => draw());

  loadPreset(presetName, state.overrides);
  requestAnimationFrame(frame);
}
