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
  choices: { legend: 'Lanes (surface)', field: 'road.surface', defaults: ['asphalt_dry'] },

  mount({ results, options, colours }) {
    const label = Object.fromEntries(options.map((o) => [o.value, o.label]));
    const viewHost = el('section', { className: 'road-box' });
    const summaryTable = el('table', { id: 'summary', className: 'summary lanes-summary' });
    const fmvssBox = el('section', { className: 'summary-box fmvss', id: 'fmvss', hidden: true, tabIndex: 0, ariaLabel: 'FMVSS 126 table' });
    const splitBox = el('section', { className: 'summary-box split-mu', id: 'split-mu', hidden: true, tabIndex: 0, ariaLabel: 'split-friction trade-off table' });
    const chartHost = el('section', { className: 'charts', id: 'charts' });
    results.append(viewHost, el('section', { className: 'summary-box', tabIndex: 0, ariaLabel: 'summary' }, el('h2', { textContent: 'Summary' }), summaryTable),
      fmvssBox, splitBox, chartHost);
    const view = makeTopView(viewHost);
    let charts = null;

    function build() {
      if (charts) for (const c of charts.all) c.destroy?.();
      chartHost.replaceChildren();
      const c = { all: [] };
      const add = (key, opts) => { c[key] = makeChart(chartHost, opts); c.all.push(c[key]); };
      add('r', { title: 'Yaw rate r', yLabel: 'rad/s', series: [{ label: 'r', color: colour('fg'), width: 2 }] });
      add('beta', { title: 'Sideslip β at the centre of gravity', yLabel: 'deg', series: [{ label: 'β', color: PALETTE[1], width: 2 }] });
      add('ay', { title: 'Lateral acceleration a_y', yLabel: 'g', series: [{ label: 'a_y', color: PALETTE[2], width: 2 }] });
      add('steer', { title: 'Steering: the steering wheel (δ_sw) and the road wheels (δ)', yLabel: 'deg',
        series: [{ label: 'δ_sw', color: PALETTE[3], width: 2 }, { label: 'δ × 10', color: PALETTE[4], dash: [5, 4] }] });
      add('slip', { title: 'Longitudinal slip κ of each wheel', yLabel: 'κ', series: WHEELS.map((w, i) => ({ label: `${w.toUpperCase()} κ`, color: PALETTE[i] })) });
      charts = c;
    }

    const cell = (v, unit = '', digits) => el('td', { className: 'value', textContent: v === null || v === undefined ? '—' : `${fmt(v, digits)}${unit}` });

    function renderSummary(runs, pins) {
      const heads = ['lane', 'steady r', 'steady β', 'max |r|', 'heading change', 'stopping distance', 'off the path', 'end'];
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
          cell(s.lateral_deviation_m, ' m', 3), el('td', { className: 'value end', textContent: end }));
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
        if (!charts) build();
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
        charts.r.set([t, b.get('r')], null, pinned(state, 'r', keep('r')));
        charts.beta.set([t, scaled('beta', DEG)], null, pinned(state, 'beta', keep('beta', DEG)));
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
