// Thin uPlot wrappers: time-series charts fed from a TraceBuffer once per animation frame.
import uPlot from 'uplot';
import { download, fileName } from './export.js';

import { colour, PALETTE } from './theme.js';

export { PALETTE };

/** True when every value of `col` is a finite number. */
function allFinite(col) {
  for (let i = 0; i < col.length; i++) if (!Number.isFinite(col[i])) return false;
  return true;
}

function width(el) {
  return Math.max(260, Math.floor(el.clientWidth || 400));
}

/** Least width of an axis relative to its values. uPlot pads a y range and snaps it to
 * round values; for data within about 1e-7 of its magnitude (theta_g resting on its bound
 * of 150 with a 1e-8 wobble, or 1 +- 1e-10) the snapped range has no width at all, its
 * smallest tick step then adds nothing at 16 decimals, and its tick loop pushes ticks until
 * the array overflows: "RangeError: Invalid array length" after seconds of a hung page, the
 * frozen run of issue 13. Such a range is widened to this relative width about its middle. */
export const MIN_RELATIVE_WIDTH = 1e-6;

/** uPlot's y range for data in `[lo, hi]` (padded by a tenth, snapped), or, where that would
 * be narrower than MIN_RELATIVE_WIDTH of the values, a range a little wider about the middle. */
export function yRange(lo, hi) {
  const r = uPlot.rangeNum(lo, hi, 0.1, true);
  return tooNarrow(r[0], r[1], magnitude(lo, hi)) ? widened(lo, hi, 0.6) : r;
}

const magnitude = (lo, hi) => Math.max(Math.abs(lo), Math.abs(hi));

/** True when `[lo, hi]` is narrower than MIN_RELATIVE_WIDTH of `scale` (never at zero). */
const tooNarrow = (lo, hi, scale) => scale > 0 && hi - lo < MIN_RELATIVE_WIDTH * scale;

/** `[lo, hi]` about its middle, `share` of the larger of its width and MIN_RELATIVE_WIDTH of
 * its magnitude on each side. */
function widened(lo, hi, share) {
  const mid = lo / 2 + hi / 2;
  const half = share * Math.max(hi - lo, MIN_RELATIVE_WIDTH * magnitude(lo, hi));
  return [mid - half, mid + half];
}

/** Draws the kept runs `pins` on `u`, faded, each in its colour, clipped to the plot. */
function drawPins(u, pins) {
  if (!pins.length) return;
  const ctx = u.ctx;
  const { left, top, width: w, height: h } = u.bbox;
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top, w, h);
  ctx.clip();
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1.5 * (globalThis.devicePixelRatio || 1);
  pins.forEach((p) => {
    const [xs, ...ys] = p.data;
    ctx.strokeStyle = p.colour;
    ctx.setLineDash(p.dash ?? []);
    // At most about two points a pixel.
    const stride = Math.max(1, Math.floor(xs.length / (2 * w)));
    for (const col of ys) {
      ctx.beginPath();
      let open = false;
      for (let i = 0; i < xs.length; i += stride) {
        const x = xs[i];
        const y = col[i];
        if (!Number.isFinite(x) || !Number.isFinite(y)) { open = false; continue; }
        const px = u.valToPos(x, 'x', true);
        const py = u.valToPos(y, 'y', true);
        if (open) ctx.lineTo(px, py);
        else ctx.moveTo(px, py);
        open = true;
      }
      ctx.stroke();
    }
  });
  ctx.restore();
}

/** A chart of `series` ([{label, color, dash?}]) against x, in `host`. */
export function makeChart(host, { title, xLabel = 't [s]', yLabel, series, time = true, height = 190, yLog = false }) {
  const box = document.createElement('figure');
  box.className = 'chart';
  host.append(box);
  // Kept runs ("pins"): [{data: [x, ...ys], colour}], drawn faded under the live series,
  // and their extents widen the axes' auto ranges (x only when no window is set).
  let pins = [];
  let windowed = false;
  const pinExtent = (axis) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const p of pins) {
      for (const col of axis === 'x' ? [p.data[0]] : p.data.slice(1)) {
        for (let i = 0; i < col.length; i++) {
          const v = col[i];
          if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
        }
      }
    }
    return [lo, hi];
  };
  const widen = (axis) => (u, min, max) => {
    let [lo, hi] = [min, max];
    if (pins.length && !(axis === 'x' && windowed)) {
      const [plo, phi] = pinExtent(axis);
      if (plo <= phi) { lo = lo === null || !Number.isFinite(lo) ? plo : Math.min(lo, plo); hi = hi === null || !Number.isFinite(hi) ? phi : Math.max(hi, phi); }
    }
    if (lo === null || hi === null || !Number.isFinite(lo) || !Number.isFinite(hi)) return [null, null];
    // uPlot's own rules: x as the data spans it, y padded by a tenth (its rangePad).
    if (axis === 'x') return hi > lo && tooNarrow(lo, hi, magnitude(lo, hi)) ? widened(lo, hi, 0.5) : [lo, hi];
    return yRange(lo, hi);
  };
  const opts = {
    title,
    width: width(box),
    height,
    scales: { x: { time: false, range: widen('x') }, y: yLog ? { distr: 3, log: 10 } : { range: widen('y') } },
    hooks: { draw: [(u) => drawPins(u, pins)] },
    axes: [xLabel, yLabel].map((label, i) => ({
      label,
      size: i ? 60 : 36,
      stroke: colour('fg'),
      grid: { stroke: colour('line'), width: 1 },
      ticks: { stroke: colour('line'), width: 1 },
    })),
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
  let plot = new uPlot(opts, empty, box);
  box.uplot = plot; // for tests and embedding pages
  /** A fresh plot in place of one whose drawing threw: uPlot draws in a commit that, when it
   * throws, is left marked as queued, and that plot would never draw again (the frozen chart
   * of issue 13). */
  const rebuild = () => {
    try { plot.destroy(); } catch { /* the broken plot's own state is not needed */ }
    plot = new uPlot(opts, empty, box);
    box.prepend(plot.root);
    box.uplot = plot;
  };
  // PNG of the chart: its canvas (the plot, axes and series) on a white ground.
  const png = document.createElement('button');
  png.type = 'button';
  png.className = 'chart-png';
  png.textContent = 'PNG';
  png.title = 'this chart as a PNG image';
  png.addEventListener('click', () => {
    const src = plot.ctx.canvas;
    const out = document.createElement('canvas');
    out.width = src.width;
    out.height = src.height;
    const g = out.getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, out.width, out.height);
    g.drawImage(src, 0, 0);
    out.toBlob((blob) => download(fileName(String(title ?? 'chart').slice(0, 60), 'png'), blob), 'image/png');
  });
  box.append(png);
  // A text alternative for screen readers: what the chart shows, its series' ranges and final
  // values and the lab's key metric (`note`). Rewritten at most once a second, and once more
  // after the last data (a run's end), so that it never stays at a first chunk.
  box.setAttribute('role', 'figure');
  box.setAttribute('aria-label', title ?? 'chart');
  const alt = document.createElement('p');
  alt.className = 'sr-only chart-alt';
  box.append(alt);
  let altAt = -Infinity;
  let altTimer = null;
  let latest = null;
  let note = '';
  const describe = (data) => {
    latest = data;
    const now = performance.now();
    if (now - altAt < 1000) {
      altTimer ??= setTimeout(() => { altTimer = null; describe(latest); }, 1000 - (now - altAt));
      return;
    }
    altAt = now;
    alt.textContent = describeData(title, xLabel, series, data, note);
  };
  const failed = document.createElement('p');
  failed.className = 'view-error';
  failed.hidden = true;
  box.append(failed);
  const onResize = () => { try { plot.setSize({ width: width(box), height }); } catch (e) { console.error('chart', title, e); rebuild(); } };
  window.addEventListener('resize', onResize);
  return {
    get plot() { return plot; },
    el: box,
    /** Replaces the data; with `window` = [min, max] the x axis shows that range; `kept`
     * are the pinned runs to draw under it ([{data: [x, ...ys], colour, dash?}]). A value
     * that is not finite (NaN: one that does not apply, such as the target slip of no ABS;
     * an overflow) becomes a gap. A chart that fails to draw says so in its own box, and the
     * rest of the page goes on. */
    set(data, window, kept = []) {
      try {
        pins = kept;
        windowed = !!window;
        const cols = data.map((col, i) => (i > 0 && !allFinite(col) ? Array.from(col, (v) => (Number.isFinite(v) ? v : null)) : col));
        // In one batch, so that uPlot draws here, inside this try, and not in a later
        // microtask whose exception nothing would catch.
        plot.batch(() => {
          plot.setData(cols, true);
          if (window && Number.isFinite(window[0]) && Number.isFinite(window[1])
            && window[1] > window[0] && !tooNarrow(window[0], window[1], magnitude(window[0], window[1]))) {
            plot.setScale('x', { min: window[0], max: window[1] });
          }
        });
        failed.hidden = true;
        describe(data);
      } catch (e) {
        console.error('chart', title, e); // for the console and the tests: a failure is a bug
        failed.textContent = `This chart could not be drawn: ${e?.message ?? e}. The run goes on; the chart tries again with the next data.`;
        failed.hidden = false;
        pins = [];
        rebuild();
      }
    },
    /** The lab's key metric for the text alternative (`max |e| 8.6e-4 rad`). */
    setNote(text) {
      if (text === note) return;
      note = text;
      if (latest) alt.textContent = describeData(title, xLabel, series, latest, note);
    },
    /** The text alternative as it stands. */
    get alt() { return alt.textContent; },
    destroy() {
      window.removeEventListener('resize', onResize);
      clearTimeout(altTimer);
      plot.destroy();
      box.remove();
    },
  };
}

/** A chart's data in words: the x range, each series' range and last value, and `note`. */
export function describeData(title, xLabel, series, data, note = '') {
  const stats = (col) => {
    let lo = Infinity;
    let hi = -Infinity;
    let last = null;
    for (let i = 0; i < col.length; i++) {
      if (Number.isFinite(col[i])) {
        lo = Math.min(lo, col[i]);
        hi = Math.max(hi, col[i]);
        last = col[i];
      }
    }
    return { lo, hi, last };
  };
  const p = (v) => Number(v).toPrecision(3);
  const x = stats(data[0] ?? []);
  const xs = x.lo <= x.hi ? `${xLabel} from ${p(x.lo)} to ${p(x.hi)}` : `${xLabel}: no values yet`;
  const parts = series.map((s, i) => {
    const c = stats(data[i + 1] ?? []);
    return c.lo <= c.hi ? `${s.label} from ${p(c.lo)} to ${p(c.hi)}, at the end ${p(c.last)}` : `${s.label}: no values`;
  });
  return `${title ?? 'Chart'}: ${xs}; ${parts.join('; ')}.${note ? ` ${note}` : ''}`;
}
