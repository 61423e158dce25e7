// The ABS lab (report section 3): several controllers braking at once in parallel lanes on
// the same road, the charted lane's signals, the mu-slip operating point and a delay sweep.
// The page shell owns the presets, panel, player and URL; this module declares the lanes
// and draws them.
import { colour } from '../theme.js';
import { withPath } from '../config_edit.js';
import { el, inUse } from '../form.js';
import { fmt } from '../format.js';
import { makeChart, PALETTE } from '../charts.js';
import { makeSweepRunner } from '../sweep.js';
import { makeRoadView } from './road_view.js';
import { makeMuSlipView } from './mu_slip_view.js';
import { pinned } from '../pins.js';
import theory from './theory.js';

const DELAYS_MS = [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50];
const FUZZY_LABELS = ['NB', 'NS', 'ZE', 'PS', 'PB'];
const DEFAULT_TABLE = [[0, 0], [0.15, 0.9], [1, 0.7]];

export const absLab = {
  name: 'abs',
  theory,
  defaultPreset: 'abs-dry-smc',
  speeds: [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50],
  choices: { legend: 'Lanes', field: 'controller.kind', defaults: ['none', 'bang_bang', 'fuzzy', 'sliding_mode', 'surface_id'] },

  /** A road surface of one's own starts from a small table. */
  adjust(candidate, path, value) {
    if (path === 'road.0.surface' && value === 'table' && !(candidate.road[0].table ?? []).length) {
      return withPath(candidate, 'road.0.table', DEFAULT_TABLE);
    }
    return candidate;
  },
  adjusted: (path) => (path === 'road.0.surface' ? ['road.0.table'] : []),

  onPreset(name, state) {
    if (name.startsWith('mathworks')) state.lanes = ['none', 'bang_bang'];
  },

  mount({ results, side, controller, engine, options, colours }) {
    const label = Object.fromEntries(options.map((o) => [o.value, o.label]));

    // Second road segment (a split road): a lab control over the `road` field.
    const splitSurface = el('select', { id: 'split-surface' });
    splitSurface.append(el('option', { value: '', textContent: 'none' }));
    const splitFrom = el('input', { id: 'split-from', type: 'text', inputMode: 'decimal', value: '15' });
    const splitError = el('span', { className: 'error' });
    const roadBox = el('fieldset', { id: 'road-change' }, el('legend', { textContent: 'Road change' }),
      el('label', { className: 'field' }, el('span', { className: 'name', textContent: 'then' }), splitSurface, el('span', { className: 'unit' })),
      el('label', { className: 'field' }, el('span', { className: 'name', textContent: 'from' }), splitFrom, el('span', { className: 'unit', textContent: 'm' })),
      splitError);
    const surfaceField = controller.fields.find((f) => f.path === 'road.0.surface');
    for (const o of surfaceField.options.filter((o) => o.value !== 'table')) splitSurface.append(el('option', { value: o.value, textContent: o.label }));
    side.querySelector('#params').prepend(roadBox);
    const onSplit = () => {
      const config = controller.state.config;
      const surface = splitSurface.value;
      const road = surface ? [config.road[0], { from_m: Number(splitFrom.value), surface }] : [config.road[0]];
      controller.edit('road', road);
    };
    splitSurface.addEventListener('change', onSplit);
    splitFrom.addEventListener('change', onSplit);

    const ruleBox = el('details', { className: 'rules', id: 'fuzzy-rules', open: true });
    side.append(ruleBox);
    const roadHost = el('section', { className: 'road-box' });
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
    const sweepBtn = el('button', { id: 'sweep', type: 'button', textContent: 'Sweep delay 0–50 ms' });
    const sweepHost = el('section', { className: 'charts sweep', id: 'sweep-chart' });
    results.append(roadHost, el('section', { className: 'summary-box', tabIndex: 0, ariaLabel: 'summary' }, el('h2', { textContent: 'Stopping distances' }), summaryTable),
      chartHost, el('div', { className: 'toolbar' }, sweepBtn), sweepHost);
    const roadView = makeRoadView(roadHost);
    let charts = null;
    let skids = new Map();

    function renderRules(config, lanes) {
      const c = config.controller;
      const fuzzy = lanes.includes('fuzzy') || (c.kind === 'surface_id' && c.id_inner === 'fuzzy');
      ruleBox.hidden = !fuzzy;
      if (!fuzzy) return;
      const head = el('tr', {}, el('th', { textContent: 'e \\ ė' }), ...FUZZY_LABELS.map((l) => el('th', { textContent: l })));
      const rows = c.fuzzy_table.map((row, i) => el('tr', {}, el('th', { textContent: FUZZY_LABELS[i] }),
        ...row.map((v) => {
          const td = el('td', { textContent: v.toFixed(1) });
          // An opaque tint of blue (applies) or red (releases) over white, under dark text in
          // either theme: 4.5:1 and more at every value.
          const a = 0.15 + 0.5 * Math.abs(v);
          const [r, g, b] = v > 0 ? [31, 95, 168] : [180, 35, 24];
          const mix = (c) => Math.round(255 + (c - 255) * (v === 0 ? 0 : a));
          td.style.background = `rgb(${mix(r)}, ${mix(g)}, ${mix(b)})`;
          td.style.color = '#111';
          return td;
        })));
      ruleBox.replaceChildren(el('summary', { textContent: 'Fuzzy rule table (Ṗ / Ṗmax)' }),
        el('p', { className: 'hint', textContent: 'Rows: slip error e = λ − λ*; columns: slip rate. + applies, − releases.' }),
        el('table', { className: 'rule-table' }, head, ...rows));
    }

    /** The charts for trace columns `names`; with `sensed`, the speed chart also draws the
     * estimated speed and the tone-wheel readings beside the truth. */
    function build(names, sensed) {
      if (charts) for (const c of charts.all) c.destroy?.();
      chartHost.replaceChildren();
      const wheels = names.filter((n) => n.endsWith('_slip')).map((n) => n.slice(0, -5));
      const c = { all: [], wheels, sensed, names: names.join(',') + (sensed ? ',sensed' : '') };
      const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
      const speedSeries = [{ label: 'v', color: colour('fg'), width: 2 }, ...wheels.map((w, i) => ({ label: `${w} ωR`, color: PALETTE[i] }))];
      if (sensed) {
        speedSeries.push({ label: 'v_ref (estimated)', color: colour('fg'), dash: [6, 4] },
          ...wheels.map((w, i) => ({ label: `${w} ωR sensed`, color: PALETTE[i], dash: [2, 3] })));
      }
      add('speed', { title: sensed ? 'Speeds: true (solid) and as the ABS unit senses them (dashed)' : 'Vehicle speed v and wheel speeds ωR', yLabel: 'm/s',
        series: speedSeries });
      add('slip', { title: 'Slip λ (8) against its target λ*', yLabel: 'λ',
        series: wheels.flatMap((w, i) => [{ label: `${w} λ`, color: PALETTE[i] }, { label: `${w} λ*`, color: PALETTE[i], dash: [5, 4] }]) });
      add('pressure', { title: 'Brake pressure P', yLabel: 'bar', series: wheels.map((w, i) => ({ label: `${w} P`, color: PALETTE[i] })) });
      c.mu = makeMuSlipView(chartHost);
      charts = c;
    }

    /** Skid marks where a wheel's slip reached the summary's lock threshold. */
    function updateSkids(run) {
      const b = run.buffers[0];
      const lock = run.summary.lock_slip;
      const s = skids.get(run.key) ?? { marks: [], scanned: 0 };
      const x = b.get('x');
      const slips = b.names.filter((n) => n.endsWith('_slip')).map((n) => b.get(n));
      for (let i = s.scanned; i < b.length; i++) {
        const locked = slips.some((v) => v[i] >= lock);
        const last = s.marks[s.marks.length - 1];
        if (locked) {
          if (last && last.open) last[1] = x[i];
          else s.marks.push(Object.assign([x[i], x[i]], { open: true }));
        } else if (last) last.open = false;
      }
      s.scanned = b.length;
      skids.set(run.key, s);
      return s.marks;
    }

    function renderSummary(runs, pins = []) {
      // With realistic sensors a column for the speed estimate's worst error.
      const sensed = runs.some((r) => r.summary.estimated_speed_max_error !== null && r.summary.estimated_speed_max_error !== undefined);
      // With the Burckhardt fit, a column for the fitted optimum slip of each wheel.
      const fitted = runs.some((r) => (r.summary.wheels ?? []).some((w) => w.fitted_optimum_slip !== null && w.fitted_optimum_slip !== undefined));
      // Under the error-controlled integrator, a column for its steps and rejections.
      const adaptive = runs.some((r) => (r.summary.rejected_steps ?? 0) > 0);
      // With the low-speed hold, when it took over (the first wheel).
      const holdSince = (s) => (s.wheels ?? []).map((w) => w.hold_since_s).filter((v) => v !== null && v !== undefined);
      const held = runs.some((r) => holdSince(r.summary).length > 0);
      const heads = ['lane', 'distance', 'ratio to ideal', 'time', 'lock time', 'cycles', 'μ used', ...(sensed ? ['max |v_ref − v|'] : []), ...(fitted ? ['fitted λ*'] : []), ...(held ? ['hold from'] : []), ...(adaptive ? ['steps (rejected)'] : [])];
      const head = el('tr', {}, ...heads.map((h) => el('th', { textContent: h })));
      // A row per lane, then one per kept run (its charted lane).
      const kept = pins.map((p) => ({ ...p, time: p.summary.stopping_time_s ?? 0, name: `kept ${p.n} (${label[p.key] ?? p.key})` }));
      const rows = [...runs, ...kept].map((r) => {
        const s = r.summary;
        const done = r.finished;
        const distance = s.stopping_distance_m === null ? (done ? 'no stop' : '…') : `${fmt(s.stopping_distance_m)} m`;
        const row = el('tr', { className: r.id ? 'kept' : '' }, el('th', { textContent: r.name ?? label[r.key] }),
          el('td', { className: 'value distance', textContent: distance }),
          el('td', { className: 'value', textContent: s.ratio_to_ideal === null ? '…' : fmt(s.ratio_to_ideal, 3) }),
          el('td', { className: 'value', textContent: `${fmt(s.stopping_time_s ?? r.time, 3)} s` }),
          el('td', { className: 'value', textContent: s.lock_time_s === null ? '—' : `${fmt(s.lock_time_s, 3)} s` }),
          el('td', { className: 'value', textContent: fmt(s.abs_cycles) }),
          el('td', { className: 'value', textContent: fmt(s.mean_mu_utilisation, 3) }));
        if (sensed) {
          const e = s.estimated_speed_max_error;
          row.append(el('td', { className: 'value speed-error', textContent: e === null || e === undefined ? '—' : `${fmt(e, 3)} m/s` }));
        }
        if (fitted) {
          // Each wheel's fitted optimum, and the built-in surface when its table steered
          // instead (identification by fit hands over to the catalogue it cannot beat).
          const slips = (s.wheels ?? []).filter((w) => w.fitted_optimum_slip !== null && w.fitted_optimum_slip !== undefined)
            .map((w) => `${fmt(w.fitted_optimum_slip, 3)}${w.fit_steers === false && w.identified_surface ? ` (${w.identified_surface} steers)` : ''}`);
          row.append(el('td', { className: 'value fitted-optimum', textContent: slips.length ? slips.join(' / ') : '—' }));
        }
        if (held) {
          const since = holdSince(s);
          row.append(el('td', { className: 'value hold-since', textContent: since.length ? `${fmt(Math.min(...since), 3)} s` : '—' }));
        }
        if (adaptive) {
          row.append(el('td', { className: 'value steps', textContent: `${fmt(s.steps)} (${fmt(s.rejected_steps ?? 0)})` }));
        }
        row.dataset.key = r.id ?? r.key;
        return row;
      });
      summaryTable.replaceChildren(head, ...rows);
      // The key metric in the charts' text alternatives and the μ-slip figure's description.
      const note = `Stopping distances: ${runs.map((r) => `${label[r.key] ?? r.key} ${r.summary.stopping_distance_m === null ? (r.finished ? 'no stop' : 'not yet stopped') : `${fmt(r.summary.stopping_distance_m)} m`}`).join(', ')}.`;
      for (const c of charts?.all ?? []) c.setNote?.(note);
    }

    const sweeper = makeSweepRunner(engine, sweepBtn, 'Sweep delay 0–50 ms');

    async function sweep() {
      if (sweeper.busy()) {
        sweeper.cancel();
        return;
      }
      sweepHost.replaceChildren();
      const delays = DELAYS_MS.map((d) => d / 1000);
      const lanes = controller.runs();
      // Each lane without and, where its law takes it (the schema says which), with the
      // prediction over the delay, drawn dashed.
      const predictor = controller.fields.find((f) => f.path === 'controller.predictor');
      const jobs = [];
      for (const lane of lanes) {
        const at = (config) => delays.map((d) => withPath(config, 'brake.delay', d));
        const off = withPath(lane.config, 'controller.predictor', false);
        jobs.push({ label: label[lane.key], key: lane.key, configs: at(off) });
        const on = withPath(lane.config, 'controller.predictor', true);
        if (predictor && inUse(predictor, on)) {
          jobs.push({ label: `${label[lane.key]} + predictor`, key: lane.key, predicted: true, configs: at(on) });
        }
      }
      const results = await sweeper.run(jobs.map(({ label: l, key, configs }) => ({ label: l, key, configs })));
      if (!results) return;
      const series = [];
      const data = [Float64Array.from(DELAYS_MS)];
      const notes = [];
      results.forEach((r, i) => {
        if (r.failed) {
          notes.push(`${r.label}: ${r.failed}`);
          return;
        }
        data.push(Float64Array.from(r.summaries, (s) => s.stopping_distance_m ?? NaN));
        series.push({ label: r.label, color: colours[jobs[i].key], width: 2, dash: jobs[i].predicted ? [6, 4] : undefined });
      });
      if (notes.length) sweepHost.append(el('p', { className: 'general-error', textContent: notes.join(' ') }));
      if (!series.length) return;
      const chart = makeChart(sweepHost, { title: 'Stopping distance against transport delay T_d', xLabel: 'T_d [ms]', yLabel: 'm', series, time: false, height: 230 });
      chart.set(data);
    }
    sweepBtn.addEventListener('click', sweep);

    return {
      config(config) {
        splitSurface.value = config.road[1]?.surface ?? '';
        if (config.road[1]) splitFrom.value = String(config.road[1].from_m);
        renderRules(config, controller.runs().map((r) => r.key));
      },
      error(path, message) {
        if (path !== 'road' && !path.startsWith('road.1')) return false;
        splitError.textContent = message;
        return true;
      },
      clearErrors() { splitError.textContent = ''; },
      reset() {
        skids = new Map();
        roadView.reset();
      },
      render(state) {
        // The worker runs the charted lane first; the page lists the lanes in their order.
        const order = options.map((o) => o.value);
        const runs = [...state.runs].sort((a, b) => order.indexOf(a.key) - order.indexOf(b.key));
        const focus = state.runs[0];
        if (!focus) return;
        const info = focus.info;
        const b = focus.buffers[0];
        // Realistic sensors write the estimated speed from the first row; ideal ones NaN.
        const sensed = b.length > 0 && Number.isFinite(b.get('v_est')?.[0]);
        if (!charts || charts.names !== b.names.join(',') + (sensed ? ',sensed' : '')) build(b.names, sensed);
        const lanes = runs.map((r) => ({
          label: label[r.key],
          colour: colours[r.key],
          x: r.snapshot?.x ?? 0,
          stop: r.finished ? r.summary.stopping_distance_m : null,
          skids: updateSkids(r),
        }));
        roadView.draw(lanes, info);
        const t = b.get('t');
        const speeds = [t, b.get('v'), ...charts.wheels.map((w) => b.get(`${w}_omega_r`))];
        if (charts.sensed) speeds.push(b.get('v_est'), ...charts.wheels.map((w) => b.get(`${w}_omega_r_sensed`)));
        // The kept runs: the charted lane's speeds, slips and pressures (of their own wheels).
        const wheelsOf = (x) => x.names.filter((n) => n.endsWith('_slip')).map((n) => n.slice(0, -5));
        const keptCols = (suffixes, lead = []) => (x) => [x.get('t'), ...lead.map((n) => x.get(n)), ...wheelsOf(x).flatMap((w) => suffixes.map((sfx) => x.get(`${w}${sfx}`)))];
        charts.speed.set(speeds, null, pinned(state, 'speed', keptCols(['_omega_r'], ['v'])));
        charts.slip.set([t, ...charts.wheels.flatMap((w) => [b.get(`${w}_slip`), b.get(`${w}_target`)])], null, pinned(state, 'slip', keptCols(['_slip'])));
        charts.pressure.set([t, ...charts.wheels.map((w) => b.get(`${w}_pressure`))], null, pinned(state, 'pressure', keptCols(['_pressure'])));
        const n = b.length;
        const seg = n ? b.get('segment')[n - 1] : 0;
        const w0 = charts.wheels[0];
        const slip = b.get(`${w0}_slip`);
        const mu = b.get(`${w0}_mu`);
        const trail = [];
        for (let i = Math.max(0, n - 150); i < n; i++) trail.push([slip[i], mu[i]]);
        charts.mu.draw(info.segments[seg] ?? info.segments[0], trail, focus.snapshot?.fitted?.[0] ?? null);
        renderSummary(runs, state.pins);
      },
      status(state) {
        const runs = state.runs;
        if (!runs.length || !runs[0].info) return '';
        const t = Math.max(...runs.map((r) => r.time));
        const done = runs.every((r) => r.finished);
        // The dead time's bound when the delay costs a visible amount: no law stops shorter.
        const { ideal_distance_m: ideal, dead_time_bound_m: bound } = runs[0].info;
        const floor = bound > ideal * 1.01 ? ` · no law below ${bound.toFixed(1)} m with the ${fmt(state.config.brake.delay * 1000, 3)} ms delay (×${(bound / ideal).toFixed(3)})` : '';
        return `t = ${t.toFixed(2)} s · ideal ${ideal.toFixed(1)} m${floor}${done ? ' · done' : ''}`;
      },
    };
  },
};
