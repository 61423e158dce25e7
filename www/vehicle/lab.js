// The vehicle test bed (the report's ground vehicle): a car that brakes, steers and skids, in
// a top-down view with its path, the charts of yaw rate, sideslip, lateral acceleration,
// steering and wheel slips, the summary of each lane (the same manoeuvre on other surfaces)
// and the FMVSS 126 table of a sine with dwell. The page shell owns the rest.
import { colour } from '../theme.js';
import { el } from '../form.js';
import { fmt } from '../format.js';
import { makeChart, PALETTE } from '../charts.js';
import { pinned } from '../pins.js';
import { makeTopView } from './top_view.js';
import theory from './theory.js';

const WHEELS = ['fl', 'fr', 'rl', 'rr'];
const DEG = 180 / Math.PI;

export const vehicleLab = {
  name: 'vehicle',
  theory,
  defaultPreset: 'vehicle-step-steer',
  speeds: [0.1, 0.25, 0.5, 1, 2, 5],
  choices: [
    { legend: 'Lanes (surface)', field: 'road.surface', defaults: ['asphalt_dry'] },
    { legend: 'ESC laws compared', field: 'esc.kind', defaults: [] },
  ],
  // The sine with dwell with ESC races the car without ESC, the PID baseline and each adaptive
  // law (issue 30); the snow step races its ESC against the car without one, beside the
  // default dry lane; the other presets drop those lanes.
  onPreset(name, state) {
    const laws = ['off', 'pid', 'fuzzy', 'rbf', 'self_organising'];
    const others = (state.lanes ?? []).filter((k) => !laws.includes(k));
    if (name === 'vehicle-sine-with-dwell-esc') state.lanes = laws;
    else if (name === 'vehicle-step-steer-snow-esc') state.lanes = [...others, 'off'];
    else if (state.lanes) state.lanes = others;
  },

  mount({ results, options, colours }) {
    const label = Object.fromEntries(options.map((o) => [o.value, o.label]));
    const viewHost = el('section', { className: 'road-box' });
    const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
    const fmvssBox = el('section', { className: 'summary-box fmvss', id: 'fmvss', hidden: true, tabIndex: 0, ariaLabel: 'FMVSS 126 table' });
    const splitBox = el('section', { className: 'summary-box split-mu', id: 'split-mu', hidden: true, tabIndex: 0, ariaLabel: 'split-friction trade-off table' });
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    const escNote = el('p', { className: 'note', id: 'esc-note', hidden: true });
    results.append(viewHost, el('section', { className: 'summary-box', tabIndex: 0, ariaLabel: 'summary' }, el('h2', { textContent: 'Summary' }), summaryTable, escNote),
      fmvssBox, splitBox, chartHost);
    const view = makeTopView(viewHost);
    let charts = null;

    // With ESC the yaw chart carries the reference, and two charts more: sigma within
    // Theorem 2's bound, and the corrective moment.
    function build(esc) {
      if (charts) for (const c of charts.all) c.destroy?.();
      chartHost.replaceChildren();
      const c = { all: [], esc };
      const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
      add('r', { title: esc ? 'Yaw rate r and the ESC\'s reference r_ref' : 'Yaw rate r', yLabel: 'rad/s',
        series: [{ label: 'r', color: colour('fg'), width: 2 }, ...(esc ? [{ label: 'r_ref', color: PALETTE[5], dash: [6, 4] }] : [])] });
      if (esc) {
        add('sigma', { title: 'ESC: σ and Theorem 2\'s bound ±√(e^(−2μt) σ0² + Σε/μ)', yLabel: 'rad/s',
          series: [{ label: 'σ', color: PALETTE[0], width: 2 }, { label: '+bound', color: PALETTE[7], dash: [3, 3] }, { label: '−bound', color: PALETTE[7], dash: [3, 3] }] });
        add('mz', { title: 'ESC: the corrective yaw moment M_z', yLabel: 'N m', series: [{ label: 'M_z', color: PALETTE[2], width: 2 }] });
      }
      add('beta', { title: esc ? 'Sideslip β and the ESC\'s estimate β̂' : 'Sideslip β at the centre of gravity', yLabel: 'deg',
        series: [{ label: 'β', color: PALETTE[1], width: 2 }, ...(esc ? [{ label: 'β̂', color: PALETTE[8], dash: [6, 4] }] : [])] });
      add('ay', { title: 'Lateral acceleration a_y', yLabel: 'g', series: [{ label: 'a_y', color: PALETTE[2], width: 2 }] });
      add('steer', { title: 'Steering: the steering wheel (δ_sw) and the road wheels (δ)', yLabel: 'deg',
        series: [{ label: 'δ_sw', color: PALETTE[3], width: 2 }, { label: 'δ × 10', color: PALETTE[4], dash: [5, 4] }] });
      add('slip', { title: 'Longitudinal slip κ of each wheel', yLabel: 'κ', series: WHEELS.map((w, i) => ({ label: `${w.toUpperCase()} κ`, color: PALETTE[i] })) });
      charts = c;
    }

    const cell = (v, unit = '', digits) => el('td', { className: 'value', textContent: v === null || v === undefined ? '—' : `${fmt(v, digits)}${unit}` });

    const swdVerdict = (f) => (!f ? '—' : f.pass === null || f.pass === undefined ? `${f.runs.length} runs…` : f.pass ? 'pass' : `FAIL (${f.failed_runs} of ${f.runs.length})`);

    function renderSummary(runs, pins) {
      const heads = ['lane', 'steady r', 'steady β', 'max |r|', 'heading change', 'stopping distance', 'off the path', 'S5.2', 'end'];
      const rows = [...runs, ...pins.map((p) => ({ ...p, name: `kept ${p.n}` }))].map((r) => {
        const s = r.summary;
        const o = s.outcome ?? {};
        const end = !r.finished ? '…' : o.status === 'completed' ? (s.stopped_at_s !== null && s.stopped_at_s !== undefined ? `stopped at ${fmt(s.stopped_at_s, 3)} s` : 'completed')
          : o.status === 'diverged' ? `diverged at ${fmt(o.at_s, 3)} s (${o.variable})`
            : o.status === 'step_past_stability_limit' ? `stopped at ${fmt(o.at_s, 3)} s: dt past RK4's limit on the wheel spin (dt ≤ ${fmt(o.dt_max, 3)} s)`
              : `stopped at the ${o.limit} of ${fmt(o.at_s, 3)} s`;
        const row = el('tr', { className: r.id ? 'kept' : '' }, el('th', { textContent: r.name ?? label[r.key] ?? r.key }),
          cell(s.steady_yaw_rate, ' rad/s', 4), cell(s.steady_sideslip === null || s.steady_sideslip === undefined ? null : s.steady_sideslip * DEG, '°', 3),
          cell(s.max_abs_yaw_rate, ' rad/s', 3), cell(s.heading_change_deg, '°', 3), cell(s.stopping_distance_m, ' m', 4),
          cell(s.lateral_deviation_m, ' m', 3), el('td', { className: 'verdict', textContent: swdVerdict(s.fmvss) }), el('td', { className: 'value end', textContent: end }));
        row.dataset.key = r.id ?? r.key;
        return row;
      });
      summaryTable.replaceChildren(el('tr', {}, ...heads.map((h) => el('th', { textContent: h }))), ...rows);
      const s = runs[0].summary;
      const note = `Key metrics: max |r| ${fmt(s.max_abs_yaw_rate, 3)} rad/s, heading change ${fmt(s.heading_change_deg, 3)}°${s.stopping_distance_m === null || s.stopping_distance_m === undefined ? '' : `, stopping distance ${fmt(s.stopping_distance_m, 4)} m`}.`;
      for (const c of charts?.all ?? []) c.setNote?.(note);
    }

    function renderFmvss(summary) {
      const f = summary.fmvss;
      fmvssBox.hidden = !f;
      if (!f) return;
      const head = el('tr', {}, ...['amplitude', '× A', 'first steer', 'peak r', 'r ratio at 1.0 s (≤ 35 %)', 'r ratio at 1.75 s (≤ 20 %)', 'displacement at 1.07 s', 'S5.2'].map((h) => el('th', { textContent: h })));
      const pct = (v) => (v === null || v === undefined ? '—' : `${(100 * v).toFixed(1)} %`);
      const rows = f.runs.map((r) => {
        const row = el('tr', { className: r.pass === false ? 'fail' : '' },
          el('td', { className: 'value', textContent: `${fmt(r.amplitude_deg, 4)}°` }), el('td', { className: 'value', textContent: fmt(r.amplitude_deg / f.a_deg, 3) }),
          el('td', { textContent: r.direction }), cell(r.peak_yaw_rate, ' rad/s', 3),
          el('td', { className: 'value', textContent: pct(r.yaw_ratio_1_0s) }), el('td', { className: 'value', textContent: pct(r.yaw_ratio_1_75s) }),
          cell(r.lateral_displacement_m, ' m', 3), el('td', { className: 'verdict', textContent: r.pass === true ? 'pass' : r.pass === false ? 'FAIL' : '…' }));
        return row;
      });
      const verdict = f.pass === null || f.pass === undefined ? `${f.runs.length} runs so far` : f.pass ? 'every run passes' : `${f.failed_runs} of ${f.runs.length} runs fail`;
      fmvssBox.replaceChildren(el('h2', { textContent: `FMVSS 126 sine with dwell: A = ${fmt(f.a_deg, 4)}° (${f.a_measured ? 'measured by S7.6 on this car' : 'given'}) · ${verdict}` }),
        el('div', { className: 'table-scroll' }, el('table', { className: 'summary fmvss-table' }, head, ...rows)));
    }

    // What the ESC measured, and when Theorem 2's bound was not checked and why.
    function renderEsc(e, betaError) {
      escNote.hidden = !e;
      if (!e) return;
      const law = label[e.law] ?? e.law;
      const bound = e.bound_final === null ? 'no Lyapunov bound (the PID baseline)'
        : `Theorem 2's bound on |σ| ${fmt(e.bound_final, 4)} rad/s, ${e.bound_violations} of ${e.bound_checked} samples past it while its assumptions held`;
      const saturated = e.saturated_s > 0 || e.idle_s > 0 ? `; the theorem assumes the moment asked is made, which fails while the law asks past M_max (${fmt(e.saturated_s, 3)} s) or the yaw error is within the threshold (${fmt(e.idle_s, 3)} s): the bound is not checked then` : '';
      const units = e.units_final === null ? '' : `; ${e.units_final} units`;
      const learnt = e.g_hat_final === null ? '' : `; it learnt ĝ = ${fmt(e.g_hat_final, 3)} (1/I_z = ${fmt(e.g_nominal, 3)}: the moment a full braking makes)`;
      const lost = e.sideslip_model_lost_s > 0 ? `; its tyre model lost for ${fmt(e.sideslip_model_lost_s, 3)} s (the correction held at its bound), the kinematic relation used then` : '';
      const source = { sliding_mode: 'the sliding-mode observer', kinematic: 'the kinematic relation', true_state: 'the true state' }[e.sideslip_source] ?? e.sideslip_source;
      escNote.textContent = `ESC, ${law}: largest |r − r_ref| ${fmt(e.max_abs_yaw_error, 3)} rad/s; ${bound}${saturated}${units}${learnt}; ESC braking ${fmt(e.brake_bar_s, 4)} bar s; the sideslip from ${source}, at most ${fmt(betaError * DEG, 3)}° off${lost}.`;
    }

    // The split-friction trade-off (issue 30): each setting's stop, yaw and the driver's
    // correction, with UN R13-H's limits on the correction.
    function renderSplit(summary) {
      const rows = summary.split_mu_table;
      splitBox.hidden = !rows;
      if (!rows) return;
      const head = el('tr', {}, ...['setting', 'stopping distance', 'peak |r|', 'largest heading change', 'steering correction in 2 s (≤ 120°)', 'in all (≤ 240°)', 'end'].map((h) => el('th', { textContent: h })));
      const body = rows.map((r) => {
        const row = el('tr', { className: r.within_r13h ? '' : 'fail' }, el('th', { textContent: r.variant }),
          cell(r.stopping_distance_m, ' m', 4), cell(r.peak_yaw_rate, ' rad/s', 3), cell(r.max_heading_change_deg, '°', 3),
          cell(r.steering_correction_2s_deg, '°', 3), cell(r.steering_correction_deg, '°', 3),
          el('td', { className: 'value end', textContent: r.stopped_at_s === null ? `not stopped (${r.status})` : `stopped at ${fmt(r.stopped_at_s, 3)} s` }));
        row.dataset.variant = r.variant;
        return row;
      });
      const note = rows.length < 5 ? ` · ${rows.length} of 5 runs so far` : '';
      splitBox.replaceChildren(el('h2', { textContent: `Split friction: what ABS, select-low and the yaw-moment build-up buy and cost${note}` }),
        el('div', { className: 'table-scroll' }, el('table', { className: 'summary split-table' }, head, ...body)));
    }

    return {
      reset() { view.reset(); },
      render(state) {
        const runs = state.runs;
        const focus = runs[0];
        if (!focus || !focus.info) return;
        const esc = !!focus.summary.esc;
        if (!charts || charts.esc !== esc) build(esc);
        const cars = runs.map((r) => {
          const b = r.buffers[0];
          const n = b.length;
          const last = (name) => (n ? b.get(name)[n - 1] : 0);
          return { label: label[r.key] ?? r.key, colour: colours[r.key] ?? colour('fg'), xs: b.get('x'), ys: b.get('y'), regions: r.info?.regions,
            pose: { x: last('x'), y: last('y'), psi: last('psi'), delta: last('delta') } };
        });
        view.draw(cars, focus.info);
        const b = focus.buffers[0];
        const t = b.get('t');
        const scaled = (name, k) => b.get(name).map((v) => v * k);
        const keep = (name, k = 1) => (x) => [x.get('t'), x.get(name).map((v) => v * k)];
        charts.r.set(esc ? [t, b.get('r'), b.get('r_ref')] : [t, b.get('r')], null, pinned(state, 'r', keep('r')));
        if (esc) {
          const bound = b.get('esc_bound');
          charts.sigma.set([t, b.get('esc_sigma'), bound, bound.map((v) => -v)]);
          charts.mz.set([t, b.get('esc_mz')]);
        }
        renderEsc(focus.summary.esc, focus.summary.max_abs_sideslip_estimation_error);
        charts.beta.set(esc ? [t, scaled('beta', DEG), scaled('beta_hat', DEG)] : [t, scaled('beta', DEG)], null, pinned(state, 'beta', keep('beta', DEG)));
        charts.ay.set([t, scaled('a_y', 1 / 9.81)], null, pinned(state, 'ay', keep('a_y', 1 / 9.81)));
        charts.steer.set([t, scaled('delta_sw', DEG), scaled('delta', 10 * DEG)], null, pinned(state, 'steer', keep('delta_sw', DEG)));
        charts.slip.set([t, ...WHEELS.map((w) => b.get(`kappa_${w}`))], null, pinned(state, 'slip', (x) => [x.get('t'), ...WHEELS.map((w) => x.get(`kappa_${w}`))]));
        renderSummary(runs, state.pins);
        renderFmvss(focus.summary);
        renderSplit(focus.summary);
      },
      status(state) {
        const runs = state.runs;
        if (!runs.length) return '';
        const t = Math.max(...runs.map((r) => r.time));
        const s = runs[0].summary;
        const series = s.fmvss && !runs[0].finished && s.fmvss.runs.length > 0 ? ` · the FMVSS series: ${s.fmvss.runs.length} runs`
          : s.split_mu_table && !runs[0].finished ? ` · the split-friction table: ${s.split_mu_table.length} of 5 runs` : '';
        return `t = ${t.toFixed(2)} s · ${fmt(s.final_speed_kmh, 3)} km/h${series}${runs.every((r) => r.finished) ? ' · done' : ''}`;
      },
    };
  },
};
