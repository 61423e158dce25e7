// The phase plane: a chosen pair of state coordinates, the switching line S x = 0 (the other
// coordinates at zero), discrete trajectories as dots joined by segments, and the continuous
// trajectories as curves. A click reports the point under the cursor.
import { colour } from '../theme.js';
import { fitCanvas } from '../canvas.js';

export function makePhasePlane(host, onPick) {
  const box = document.createElement('figure');
  box.className = 'chart phase';
  const caption = document.createElement('figcaption');
  caption.className = 'caption';
  const canvas = document.createElement('canvas');
  canvas.id = 'phase-plane';
  canvas.title = 'click to set the initial state';
  // What the plane shows, in words (rewritten with each drawing).
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Phase plane: no trajectories yet');
  box.append(caption, canvas);
  host.append(box);
  let view = null; // {toData(px, py)}

  canvas.addEventListener('click', (ev) => {
    if (!view) return;
    const r = canvas.getBoundingClientRect();
    onPick(view.toData(ev.clientX - r.left, ev.clientY - r.top));
  });

  /** `runs`: [{label, colour, xs, ys, dots, dash, faded}], `s`: the rows of S, `pair`: [i, j]. */
  function draw(runs, s, pair) {
    const [i, j] = pair;
    const surfaceRows = Array.isArray(s[0]) ? s : [s];
    caption.textContent = surfaceRows.length === 1
      ? `Phase plane x${i + 1}–x${j + 1} with the switching line S x = 0`
      : `Phase plane x${i + 1}–x${j + 1} with the switching lines of the ${surfaceRows.length} rows of S (solid the first, dashed the others; the other coordinates at 0)`;
    const w = Math.max(300, box.clientWidth - 8 || 500);
    // The legend goes below the plot, in as many columns of 200 px as fit, so it never
    // covers a trajectory.
    const plotH = 340;
    const cols = Math.max(1, Math.floor((w - 48) / 200));
    const legendRows = Math.ceil(runs.length / cols);
    const h = plotH + 6 + 14 * legendRows;
    const g = fitCanvas(canvas, w, h);
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const r of runs) {
      for (let k = 0; k < r.xs.length; k++) {
        if (!Number.isFinite(r.xs[k]) || !Number.isFinite(r.ys[k])) continue;
        x0 = Math.min(x0, r.xs[k]); x1 = Math.max(x1, r.xs[k]);
        y0 = Math.min(y0, r.ys[k]); y1 = Math.max(y1, r.ys[k]);
      }
    }
    if (!Number.isFinite(x0)) [x0, x1, y0, y1] = [-1, 1, -1, 1];
    const padX = Math.max((x1 - x0) * 0.12, 0.05);
    const padY = Math.max((y1 - y0) * 0.12, 0.05);
    x0 -= padX; x1 += padX; y0 -= padY; y1 += padY;
    const l = 48, r = w - 10, t = 10, b = plotH - 30;
    const X = (v) => l + ((r - l) * (v - x0)) / (x1 - x0);
    const Y = (v) => b - ((b - t) * (v - y0)) / (y1 - y0);
    view = { toData: (px, py) => [x0 + ((px - l) * (x1 - x0)) / (r - l), y0 + ((b - py) * (y1 - y0)) / (b - t)] };
    g.strokeStyle = colour('line');
    g.strokeRect(l, t, r - l, b - t);
    g.fillStyle = colour('muted');
    g.font = '11px system-ui, sans-serif';
    g.fillText(x0.toPrecision(3), l, plotH - 14);
    g.fillText(x1.toPrecision(3), r - 40, plotH - 14);
    g.fillText(y1.toPrecision(3), 4, t + 10);
    g.fillText(y0.toPrecision(3), 4, b);
    g.fillText(`x${i + 1}`, (l + r) / 2, plotH - 14);
    g.fillText(`x${j + 1}`, 4, (t + b) / 2);
    // Axes through zero.
    g.strokeStyle = colour('muted');
    if (x0 < 0 && x1 > 0) { g.beginPath(); g.moveTo(X(0), t); g.lineTo(X(0), b); g.stroke(); }
    if (y0 < 0 && y1 > 0) { g.beginPath(); g.moveTo(l, Y(0)); g.lineTo(r, Y(0)); g.stroke(); }
    // The switching line s_i x_i + s_j x_j = 0 of each row of S (one per input; a row
    // without x_i and x_j has no line in this plane).
    g.save();
    g.beginPath(); g.rect(l, t, r - l, b - t); g.clip();
    g.strokeStyle = colour('fg');
    g.lineWidth = 2.5;
    surfaceRows.forEach((row, q) => {
      if (Math.abs(row[i]) <= 1e-12 && Math.abs(row[j]) <= 1e-12) return;
      g.setLineDash(q ? [8, 4] : []);
      g.beginPath();
      if (Math.abs(row[j]) > 1e-12) {
        g.moveTo(X(x0), Y((-row[i] * x0) / row[j]));
        g.lineTo(X(x1), Y((-row[i] * x1) / row[j]));
      } else {
        g.moveTo(X(0), t); g.lineTo(X(0), b);
      }
      g.stroke();
    });
    g.setLineDash([]);
    g.lineWidth = 1;
    for (const run of runs) {
      // A kept run is drawn faded.
      g.globalAlpha = run.faded ? 0.45 : 1;
      g.strokeStyle = run.colour;
      g.fillStyle = run.colour;
      g.setLineDash(run.dash ?? []);
      g.beginPath();
      run.xs.forEach((v, k) => (k ? g.lineTo(X(v), Y(run.ys[k])) : g.moveTo(X(v), Y(run.ys[k]))));
      g.stroke();
      g.setLineDash([]);
      if (run.dots) for (let k = 0; k < run.xs.length; k++) g.fillRect(X(run.xs[k]) - 1.5, Y(run.ys[k]) - 1.5, 3, 3);
    }
    g.globalAlpha = 1;
    g.restore();
    // Legend, below the plot and its axis labels.
    const legendTop = plotH + 2;
    runs.forEach((run, k) => {
      const x = l + 200 * (k % cols);
      const y = legendTop + 14 * Math.floor(k / cols);
      g.fillStyle = run.colour;
      g.fillRect(x, y + 4, 10, 3);
      g.fillStyle = colour('fg');
      g.fillText(run.label, x + 15, y + 9);
    });
    canvas.setAttribute('aria-label', describePlane(caption.textContent, runs, surfaceRows, pair));
    // For tests: where the plot ends and the legend starts, css px.
    canvas.dataset.plotBottom = String(b);
    canvas.dataset.legendTop = String(legendTop);
  }
  return { canvas, draw };
}

/** The phase plane in words: each trajectory's start, end and number of points, and the
 * switching line. */
export function describePlane(caption, runs, surfaceRows, [i, j]) {
  const p = (v) => Number(v).toPrecision(3);
  // The points with both coordinates finite: how many, the first and the last (counted in
  // place: a continuous run has thousands of points, and the label is written every draw).
  const finite = (r) => {
    let count = 0;
    let first = -1;
    let last = -1;
    for (let k = 0; k < r.xs.length; k++) {
      if (!Number.isFinite(r.xs[k]) || !Number.isFinite(r.ys[k])) continue;
      if (first < 0) first = k;
      last = k;
      count += 1;
    }
    return { count, first, last };
  };
  const parts = runs.map((r) => {
    const { count, first, last } = finite(r);
    if (!count) return `${r.label}: no points`;
    return `${r.label}${r.faded ? ' (kept)' : ''}: ${count} points from (${p(r.xs[first])}, ${p(r.ys[first])}) to (${p(r.xs[last])}, ${p(r.ys[last])})`;
  });
  const lines = surfaceRows.filter((row) => Math.abs(row[i]) > 1e-12 || Math.abs(row[j]) > 1e-12)
    .map((row) => `${p(row[i])} x${i + 1} + ${p(row[j])} x${j + 1} = 0`);
  return `${caption}. ${parts.join('; ')}.${lines.length ? ` Switching line${lines.length > 1 ? 's' : ''}: ${lines.join(', ')}.` : ''}`;
}
