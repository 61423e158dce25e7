// The tracking lab (report section 4): its runs and its views — x with x_d, e, u, σ with the
// Theorem bound, the θ components and the learned functions. The page shell does the rest.
import { colour } from '../theme.js';
import { el } from '../form.js';
import { fmt } from '../format.js';
import { makeChart, PALETTE } from '../charts.js';
import { makeSweepRunner } from '../sweep.js';
import { withPath } from '../config_edit.js';
import { makeUnitsView } from './units_view.js';
import { pinned } from '../pins.js';
import theory from './theory.js';

const WINDOW_S = 2; // seconds of history shown while playing
const TRAIL_ROWS = 300; // recorded rows of the state's trail in the units view
const NEW_UNIT_S = 0.25; // a unit added this recently (simulated time) is ringed
const EPS_FACTORS = [0.25, 0.5, 1, 2, 4];
const EPS_PATHS = ['controller.eps1', 'controller.eps2', 'controller.eps3', 'controller.eps4'];

const SUMMARY_ROWS = [
  ['max_abs_e_after_0_5s', 'max |e|, t ≥ 0.5 s', 'rad'],
  ['max_abs_e', 'max |e|', 'rad'],
  ['rms_e', 'rms e', 'rad'],
  ['max_abs_u', 'max |u|', ''],
  ['control_energy', '∫u² dt', ''],
  ['max_abs_sigma', 'max |σ| (σ̂ when x′ is estimated)', ''],
  ['envelope_violations', 'envelope violations (31)/(49) (of σ̂ when x′ is estimated)', 'samples'],
  ['envelope_min_margin', 'min envelope margin', ''],
  ['diverged_at_s', 'diverged at', 's'],
  ['envelope_peak_ratio', 'peak σ² / bound', ''],
  ['param_error_initial', '‖θ − θ*‖ at t = 0', ''],
  ['param_error_final', '‖θ − θ*‖ at the end', ''],
  ['max_k_s', 'max k_s', ''],
  ['max_lambda_dt', 'max |λ| dt of the σ mode (RK4 stable below 2.785)', ''],
  ['max_abs_estimation_error', 'max |x̂′ − x′| after settling', 'rad/s'],
  ['assumption_21', 'assumption (21): best fit within d_f', ''],
  ['best_fit_max_error', 'best fit\'s worst-case |f − θ*ᵀξ| over the region', ''],
  ['best_fit_max_error_lower', '… no θ in the bounds does better than', ''],
  ['best_fit_max_error_g', 'best fit\'s worst-case |g − θ_g*ᵀξ| (against d_g)', ''],
  ['learned_f_rms_error', 'rms of learned f − f over the visited states', ''],
  ['f_rms_visited', 'rms of f over the same states', ''],
  ['units_final', 'units at the end', ''],
  ['integrator', 'integrator that ran', ''],
  ['steps', 'steps', ''],
  ['rejected_steps', 'rejected steps', ''],
  ['smallest_step_s', 'smallest step', 's'],
];

// What assumption (21) (with (40) under controller II) says of the approximator in use.
const ASSUMPTION = {
  holds: 'holds',
  fails: 'fails: the bound (31)/(49) is not guaranteed',
  not_shown: 'not shown (d_f lies between the bounds on the best fit)',
};

/** The fuzzy rule grid's centres, for the units view (a network's come from the run). */
function ruleCentres(config) {
  const [a, b] = config.fuzzy.inputs.map((i) => i.centres ?? []);
  return a.flatMap((x) => b.map((y) => [x, y]));
}

export const trackingLab = {
  name: 'tracking',
  theory,
  defaultPreset: 'example1',
  speeds: [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100],
  // Other approximators, or other protections under an actuator limit, on the same reference
  // and seed, side by side with the charted run.
  choices: [
    { legend: 'Approximators compared', field: 'approximator.kind', defaults: [] },
    { legend: 'Protections under u_max compared', field: 'controller.anti_windup', defaults: [] },
  ],
  // The limited presets compare the three protections; the others drop those lanes.
  onPreset(name, state) {
    const protections = ['off', 'freeze', 'modified'];
    if (/-limited-/.test(name)) state.lanes = protections;
    else if (state.lanes) state.lanes = state.lanes.filter((k) => !protections.includes(k));
  },

  mount({ results, options, colours, controller, engine }) {
    const label = Object.fromEntries(options.map((o) => [o.value, o.label]));
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    const summaryTable = el('table', { id: 'summary', className: 'summary' });
    const sweepBtn = el('button', { id: 'sweep', type: 'button' });
    const sweepHost = el('section', { className: 'charts sweep', id: 'sweep-chart' });
    results.append(chartHost, el('section', { className: 'summary-box', tabIndex: 0, ariaLabel: 'summary' }, el('h2', { textContent: 'Summary' }), summaryTable),
      el('div', { className: 'toolbar' }, sweepBtn), sweepHost);

    // The epsilons' trade-off (33)/(50): every eps_i scaled together, the error against the gain.
    const sweeper = makeSweepRunner(engine, sweepBtn, 'Sweep ε ×¼ … ×4');
    sweepBtn.addEventListener('click', async () => {
      if (sweeper.busy()) {
        sweeper.cancel();
        return;
      }
      const base = controller.state.config;
      const configs = EPS_FACTORS.map((f) => EPS_PATHS.reduce((c, p) => withPath(c, p, base.controller[p.split('.')[1]] * f), base));
      const results = await sweeper.run([{ label: 'ε', configs }]);
      if (!results) return;
      sweepHost.replaceChildren();
      const [r] = results;
      if (r.failed) {
        sweepHost.append(el('p', { className: 'general-error', textContent: r.failed }));
        return;
      }
      const x = Float64Array.from(EPS_FACTORS);
      const pick = (key) => Float64Array.from(r.summaries, (s) => s[key] ?? NaN);
      makeChart(sweepHost, { title: 'max |e| for t ≥ 0.5 s against the ε scale', xLabel: 'ε / ε (set)', yLabel: 'rad', time: false, height: 200,
        series: [{ label: 'max |e|', color: '#1f77b4', width: 2 }] }).set([x, pick('max_abs_e_after_0_5s')]);
      makeChart(sweepHost, { title: 'max k_s (33)/(50) against the ε scale', xLabel: 'ε / ε (set)', yLabel: 'k_s', time: false, height: 200,
        series: [{ label: 'max k_s', color: '#d62728', width: 2 }] }).set([x, pick('max_k_s')]);
    });
    let charts = null;
    let names = null;

    function build(columns, runs) {
      if (charts) for (const c of charts.all) c.destroy();
      charts?.units?.el.remove();
      names = `${columns.join(',')}|${runs.map((r) => r.key).join(',')}`;
      const others = runs.slice(1);
      const thetaF = columns.filter((n) => n.startsWith('theta_f'));
      const thetaG = columns.filter((n) => n.startsWith('theta_g'));
      const c = { all: [], thetaFNames: thetaF, thetaGNames: thetaG };
      const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
      add('x', { title: 'Output x and reference x_d', yLabel: 'rad', series: [{ label: 'x' }, { label: 'x_d', color: '#d62728', dash: [6, 4] }] });
      add('e', { title: 'Tracking error e = x − x_d', yLabel: 'rad',
        series: [{ label: `e ${others.length ? label[runs[0].key] ?? '' : ''}` }, ...others.map((r) => ({ label: `e ${label[r.key]}`, color: colours[r.key], dash: [5, 3] }))] });
      add('u', { title: 'Control u', yLabel: 'u', series: [{ label: 'u' }] });
      const boundSeries = [{ label: '+bound', color: colour('muted'), dash: [4, 4] }, { label: '−bound', color: colour('muted'), dash: [4, 4] }];
      // Under position measurement the law's σ is σ̂, of the estimate; the Theorems bound the
      // true σ, which the trace carries beside it.
      if (columns.includes('sigma_true')) {
        add('sigma', { title: 'σ̂ (the law\'s, from the estimate), the true σ and the Theorem bound ±√(e^(−2μt)σ(0)² + ε/μ), which is about the true σ and assumes the state is measured', yLabel: 'σ',
          series: [{ label: 'σ̂' }, { label: 'true σ', color: colour('fg'), dash: [2, 2] }, ...boundSeries] });
      } else {
        add('sigma', { title: 'σ and the Theorem bound ±√(e^(−2μt)σ(0)² + ε/μ)', yLabel: 'σ', series: [{ label: 'σ' }, ...boundSeries] });
      }
      c.sigmaTrue = columns.includes('sigma_true');
      if (thetaF.length) add('thetaF', { title: 'Adaptation parameters θ_f (25)', yLabel: 'θ_f', series: thetaF.map((n, i) => ({ label: n.replace('theta_f', 'θ'), color: PALETTE[i % 12] })) });
      if (thetaG.length) add('thetaG', { title: 'Adaptation parameters θ_g', yLabel: 'θ_g', series: thetaG.map((n, i) => ({ label: n.replace('theta_g', 'θ'), color: PALETTE[i % 12] })) });
      // The learned functions of the charted run, and of each compared one.
      const hat = (sym, colour) => [{ label: `${sym} ${label[runs[0].key] ?? ''}`, color: colour, width: 2 },
        ...others.map((r) => ({ label: `${sym} ${label[r.key]}`, color: colours[r.key], dash: [5, 3] }))];
      if (thetaF.length) add('learnF', { title: 'Learned f along x′: true f vs θ_fᵀξ', xLabel: 'x′ [rad/s]', yLabel: 'f', time: false,
        series: [{ label: 'true f', color: colour('fg') }, ...hat('θ_fᵀξ', '#1f77b4')] });
      if (thetaG.length) add('learnG', { title: 'Learned g along x′: true g vs θ_gᵀξ', xLabel: 'x′ [rad/s]', yLabel: 'g', time: false,
        series: [{ label: 'true g', color: colour('fg') }, ...hat('θ_gᵀξ', '#2ca02c')] });
      if (columns.includes('x_dot_hat')) {
        add('estimate', { title: 'x′ and its sliding-mode estimate x̂′ (only x is measured)', yLabel: 'rad/s',
          series: [{ label: 'x′', color: colour('fg') }, { label: 'x̂′', color: '#d62728', dash: [4, 3] }] });
        add('estError', { title: 'Estimation error x̂′ − x′', yLabel: 'rad/s', series: [{ label: 'x̂′ − x′', color: '#d62728' }] });
      }
      if (columns.includes('param_error')) add('paramError', { title: '‖θ − θ*‖: distance to the best fit θ* on the operating region', yLabel: '‖θ − θ*‖', series: [{ label: '‖θ − θ*‖', color: '#9467bd', width: 2 }] });
      if (columns.includes('units')) add('units', { title: 'Units of the self-organising network', yLabel: 'units', series: [{ label: 'units', color: '#d62728', width: 2 }] });
      if (thetaF.length) c.plane = makeUnitsView(chartHost);
      charts = c;
    }

    function drawPlane(state, run) {
      const snap = run.snapshot;
      if (!charts.plane || !snap) return;
      const b = run.buffers[0];
      const n = b.length;
      const from = Math.max(0, n - TRAIL_ROWS);
      const network = snap.centres.length > 0;
      const recent = snap.added_at.filter((t) => t > run.time - NEW_UNIT_S).length;
      const last = snap.added_at[snap.added_at.length - 1];
      const kind = label[state.config.approximator?.kind] ?? 'fuzzy system';
      charts.plane.draw({
        title: network
          ? `${kind}: ${snap.centres.length} units${last === undefined ? '' : `, the last added at t = ${last.toFixed(2)} s`}`
          : `fuzzy system: ${ruleCentres(state.config).length} rules (the sets' centres)`,
        domains: state.config.fuzzy.inputs.map((i) => i.domain),
        centres: network ? snap.centres : ruleCentres(state.config),
        widths: snap.widths,
        trail: { xs: b.get('x').subarray(from), ys: b.get('x_dot').subarray(from) },
        state: snap.state,
        newest: recent,
      });
    }

    /** One value column per run, the charted one first, then one per kept run. */
    const FIT_KEYS = ['assumption_21', 'best_fit_max_error', 'best_fit_max_error_lower', 'best_fit_max_error_g'];
    function renderSummary(runs, pins = []) {
      const values = [...runs, ...pins].map(({ summary: s }) => ({ ...s, diverged_at_s: s.outcome?.status === 'diverged' ? s.outcome.at_s : null, assumption_21: ASSUMPTION[s.assumption_21] ?? s.assumption_21,
        // The worker draws a run before a best fit it has not cached, and sends the fit after.
        ...(s.best_fit_pending ? Object.fromEntries(FIT_KEYS.map((k) => [k, 'computing…'])) : {}) }));
      const names = [...runs.map((r) => (runs.length > 1 ? label[r.key] : 'this run')), ...pins.map((p) => `kept ${p.n}`)];
      const head = names.length > 1
        ? [el('tr', { className: 'runs' }, el('th'), ...names.map((n) => el('th', { textContent: n })), el('th'))]
        : [];
      summaryTable.replaceChildren(...head, ...SUMMARY_ROWS.map(([key, name, unit]) => {
        const row = el('tr', {}, el('th', { textContent: name }),
          ...values.map((v) => el('td', { textContent: fmt(v[key]), className: 'value' })), el('td', { textContent: unit, className: 'unit' }));
        row.dataset.key = key;
        return row;
      }));
      summaryTable.classList.toggle('diverged', ['diverged', 'step_past_stability_limit'].includes(runs[0].summary.outcome?.status));
      // The charts' text alternatives end on the run's key metric.
      const s = runs[0].summary;
      const ended = s.outcome?.status && s.outcome.status !== 'completed' && s.outcome.status !== 'running' ? ` The run ${s.outcome.status.replace(/_/g, ' ')} at t = ${fmt(s.outcome.at_s)} s.` : '';
      for (const c of charts?.all ?? []) c.setNote?.(`Key metric: max |e| ${fmt(s.max_abs_e)} rad, rms e ${fmt(s.rms_e)} rad.${ended}`);
    }

    return {
      reset() { /* the charts are rebuilt when the columns change */ },
      render(state) {
        const run = state.runs[0];
        if (!run) return;
        const b = run.buffers[0];
        if (`${b.names.join(',')}|${state.runs.map((r) => r.key).join(',')}` !== names) build(b.names, state.runs);
        const t = b.get('t');
        const now = run.time;
        const window = state.playing ? [Math.max(0, now - WINDOW_S), Math.max(WINDOW_S, now)] : null;
        // Each chart's columns from a buffer: of the charted run, and of each kept run.
        const bounds = (x) => { const up = x.get('bound').map(Math.sqrt); return [up, up.map((v) => -v)]; };
        const theta = (x, prefix) => x.matching(prefix).map((n) => x.get(n));
        const estError = (x) => { const xd = x.get('x_dot'); return x.get('x_dot_hat').map((v, i) => v - xd[i]); };
        const of = {
          x: (x) => [x.get('t'), x.get('x'), x.get('x_d')],
          e: (x) => [x.get('t'), x.get('e')],
          u: (x) => [x.get('t'), x.get('u')],
          // A kept run that measured the state: its σ is the true σ.
          sigma: (x) => [x.get('t'), x.get('sigma'), ...(charts.sigmaTrue ? [x.get('sigma_true') ?? x.get('sigma')] : []), ...bounds(x)],
          thetaF: (x) => [x.get('t'), ...theta(x, 'theta_f')],
          thetaG: (x) => [x.get('t'), ...theta(x, 'theta_g')],
          units: (x) => [x.get('t'), x.get('units')],
          paramError: (x) => [x.get('t'), x.get('param_error')],
          estimate: (x) => [x.get('t'), x.get('x_dot'), x.get('x_dot_hat')],
          estError: (x) => [x.get('t'), estError(x)],
        };
        const show = (key, data) => charts[key]?.set(data, window, pinned(state, key, of[key]));
        show('x', of.x(b));
        // A compared run's error, on the charted run's times (the same step and decimation).
        const alike = (r, name) => { const v = r.buffers[0].get(name); return v.length >= t.length ? v.subarray(0, t.length) : Float64Array.from(t, (_, i) => (i < v.length ? v[i] : NaN)); };
        show('e', [t, b.get('e'), ...state.runs.slice(1).map((r) => alike(r, 'e'))]);
        show('u', of.u(b));
        show('sigma', of.sigma(b));
        if (charts.thetaF) show('thetaF', [t, ...charts.thetaFNames.map((n) => b.get(n))]);
        if (charts.thetaG) show('thetaG', [t, ...charts.thetaGNames.map((n) => b.get(n))]);
        for (const key of ['units', 'paramError', 'estimate', 'estError']) if (charts[key]) show(key, of[key](b));
        const learned = run.snapshot?.learned;
        if (learned && charts.learnF) {
          const nan = (v) => Float64Array.from(v ?? [], (x) => (x === null ? NaN : x));
          // The compared runs' curves along the same x′ (each at its own state's x).
          const others = state.runs.slice(1).map((r) => r.snapshot?.learned ?? {});
          // A kept run's learned curve (at its own last state).
          const keptCurve = (name) => (_, p) => { const l = p.snapshot?.learned; return l ? [Float64Array.from(l.x_dot), nan(l[name])] : null; };
          charts.learnF.set([learned.x_dot, learned.f_true, nan(learned.f_hat), ...others.map((o) => nan(o.f_hat))], null, pinned(state, 'learnF', keptCurve('f_hat')));
          charts.learnF.plot.setTitle?.(`Learned f along x′ at x = ${learned.x.toFixed(3)}: true f vs θ_fᵀξ`);
          if (charts.learnG) charts.learnG.set([learned.x_dot, learned.g_true, nan(learned.g_hat), ...others.map((o) => nan(o.g_hat))], null, pinned(state, 'learnG', keptCurve('g_hat')));
        }
        drawPlane(state, run);
        renderSummary(state.runs, state.pins);
      },
      status(state) {
        const run = state.runs[0];
        if (!run) return '';
        const o = run.summary?.outcome;
        const end = o?.status === 'diverged' ? ` · diverged at t = ${fmt(o.at_s)} s (${o.variable})`
          : o?.status === 'step_past_stability_limit'
            ? ` · stopped at t = ${fmt(o.at_s)} s: the step is past RK4's stability limit on the σ mode (|λ| dt = ${fmt(o.lambda_dt, 5)} > ${fmt(o.limit, 5)}, which needs dt ≤ ${fmt(o.dt_max, 3)} s); take a smaller dt or the error-controlled integrator`
            : run.finished ? ' · done' : '';
        const s = run.summary;
        const dF = state.config?.controller?.d_f;
        const broken = s?.assumption_21 !== 'fails' ? ''
          : s.best_fit_max_error_lower > dF
            ? ` · assumption (21) fails: no fit comes closer to f than ${fmt(s.best_fit_max_error_lower, 3)} (d_f = ${fmt(dF, 3)}), so the Theorem's bound is not guaranteed`
            : ` · assumption (40) fails: the best fit of g is off by ${fmt(s.best_fit_max_error_g, 3)} (d_g = ${fmt(state.config?.controller?.d_g, 3)}), so the Theorem's bound is not guaranteed`;
        return `t = ${run.time.toFixed(2)} s of ${run.tEnd} s${end}${broken}`;
      },
    };
  },
};
