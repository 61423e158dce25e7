// Thin uPlot wrappers: time-series charts fed from a TraceBuffer once per animation frame.
import uPlot from 'uplot';

export const PALETTE = [
  '#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b',
  '#e377c2', '#7f7f7f', '#bcbd22', '#17becf', '#393b79', '#ad494a',
];

function width(el) {
  return Math.max(260, Math.floor(el.clientWidth || 400));
}

/** A chart of `series` ([{label, color, dash?}]) against x, in `host`. */
export function makeChart(host, { title, xLabel = 't [s]', yLabel, series, time = true, height = 190, yLog = false }) {
  const box = document.createElement('figure');
  box.className = 'chart';
  host.append(box);
  const opts = {
    title,
    width: width(box),
    height,
    scales: { x: { time: false }, ...(yLog ? { y: { distr: 3, log: 10 } } : {}) },
    axes: [{ label: xLabel, size: 36 }, { label: yLabel, size: 60 }],
    legend: { live: false },
    cursor: { drag: { x: true, y: false } },
    series: [
      {},
      ...series.map((s, i) => ({
        label: s.label,
        stroke: s.color ?? PALETTE[i % PALETTE.length],
        width: s.width ?? 1.25,
        dash: s.dash,
        spanGaps: false,
      })),
    ],
  };
  const empty = [[], ...series.map(() => [])];
  const plot = new uPlot(opts, empty, box);
  plot.timeAxis = time;
  const onResize = () => plot.setSize({ width: width(box), height });
  window.addEventListener('resize', onResize);
  return {
    plot,
    el: box,
    /** Replaces the data; with `window` = [min, max] the x axis shows that range. NaN (a
     * value that does not apply, such as the target slip of no ABS) becomes a gap. */
    set(data, window) {
      plot.setData(data.map((col, i) => (i > 0 && col.some(Number.isNaN) ? Array.from(col, (v) => (Number.isNaN(v) ? null : v)) : col)), true);
      if (window) plot.setScale('x', { min: window[0], max: window[1] });
    },
    destroy() {
      window.removeEventListener('resize', onResize);
      plot.destroy();
      box.remove();
    },
  };
}
