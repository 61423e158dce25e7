// The tracking lab (report section 4): its runs and its views — x with x_d, e, u, σ with the
// Theorem bound, the θ components and the learned functions. The page shell does the rest.
import { el } from '../form.js';
import { fmt } from '../lab_page.js';
import { makeChart, PALETTE } from '../charts.js';

const WINDOW_S = 2; // seconds of history shown while playing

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

export const trackingLab = {
  name: 'tracking',
  defaultPreset: 'example1',
  speeds: [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100],

  mount({ results }) {
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    const summaryTable = el('table', { id: 'summary', className: 'summary' });
    results.append(chartHost, el('section', { className: 'summary-box' }, el('h2', { textContent: 'Summary' }), summaryTable));
    let charts = null;
    let names = null;

    function build(columns) {
      if (charts) for (const c of charts.all) c.destroy();
      names = columns.join(',');
      const thetaF = columns.filter((n) => n.startsWith('theta_f'));
      const thetaG = columns.filter((n) => n.startsWith('theta_g'));
      const c = { all: [], thetaFNames: thetaF, thetaGNames: thetaG };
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
      charts = c;
    }

    function renderSummary(s) {
      const values = { ...s, diverged_at_s: s.outcome?.status === 'diverged' ? s.outcome.at_s : null };
      summaryTable.replaceChildren(...SUMMARY_ROWS.map(([key, label, unit]) => {
        const row = el('tr', {}, el('th', { textContent: label }),
          el('td', { textContent: fmt(values[key]), className: 'value' }), el('td', { textContent: unit, className: 'unit' }));
        row.dataset.key = key;
        return row;
      }));
      summaryTable.classList.toggle('diverged', s.outcome?.status === 'diverged');
    }

    return {
      reset() { /* the charts are rebuilt when the columns change */ },
      render(state) {
        const run = state.runs[0];
        if (!run) return;
        const b = run.buffers[0];
        if (b.names.join(',') !== names) build(b.names);
        const t = b.get('t');
        const now = run.time;
        const window = state.playing ? [Math.max(0, now - WINDOW_S), Math.max(WINDOW_S, now)] : null;
        const upper = b.get('bound').map(Math.sqrt);
        const lower = upper.map((v) => -v);
        charts.x.set([t, b.get('x'), b.get('x_d')], window);
        charts.e.set([t, b.get('e')], window);
        charts.u.set([t, b.get('u')], window);
        charts.sigma.set([t, b.get('sigma'), upper, lower], window);
        if (charts.thetaF) charts.thetaF.set([t, ...charts.thetaFNames.map((n) => b.get(n))], window);
        if (charts.thetaG) charts.thetaG.set([t, ...charts.thetaGNames.map((n) => b.get(n))], window);
        const learned = run.snapshot?.learned;
        if (learned && charts.learnF) {
          const nan = (v) => Float64Array.from(v, (x) => (x === null ? NaN : x));
          charts.learnF.set([learned.x_dot, learned.f_true, nan(learned.f_hat)]);
          charts.learnF.plot.setTitle?.(`Learned f along x′ at x = ${learned.x.toFixed(3)}: true f vs θ_fᵀξ`);
          if (charts.learnG) charts.learnG.set([learned.x_dot, learned.g_true, nan(learned.g_hat)]);
        }
        renderSummary(run.summary);
      },
      status(state) {
        const run = state.runs[0];
        if (!run) return '';
        const o = run.summary?.outcome;
        const end = o?.status === 'diverged' ? ` · diverged at t = ${fmt(o.at_s)} s (${o.variable})` : run.finished ? ' · done' : '';
        return `t = ${run.time.toFixed(2)} s of ${run.tEnd} s${end}`;
      },
    };
  },
};
