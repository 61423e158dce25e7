// The approximator's units in the (x, x′) plane: a network's centres with a one-width ellipse
// each (the newest ringed), or the fuzzy rule grid's centres, the state now and its recent
// trail. Hand-drawn: a scatter over a state plane is not a uPlot chart.
import { colour } from '../theme.js';
import { fitCanvas } from '../canvas.js';

export function makeUnitsView(host) {
  const box = document.createElement('figure');
  box.className = 'chart';
  const caption = document.createElement('figcaption');
  caption.className = 'caption';
  const canvas = document.createElement('canvas');
  canvas.id = 'units';
  canvas.setAttribute('role', 'img');
  box.append(caption, canvas);
  host.append(box);

  /** `domains`: [[lo, hi], [lo, hi]]; `centres`: [[x, x′]]; `widths`: [w, w′] or null;
   * `trail`: {xs, ys}; `state`: [x, x′]; `newest`: how many of the last centres to ring. */
  function draw({ title, domains, centres, widths, trail, state, newest = 0 }) {
    caption.textContent = title;
    canvas.setAttribute('aria-label', title);
    const w = Math.max(260, box.clientWidth - 8 || 400);
    const h = 210;
    const g = fitCanvas(canvas, w, h);
    const pad = { l: 44, r: 10, t: 8, b: 28 };
    const [[x0, x1], [y0, y1]] = domains;
    const px = (x) => pad.l + ((x - x0) / (x1 - x0)) * (w - pad.l - pad.r);
    const py = (y) => h - pad.b - ((y - y0) / (y1 - y0)) * (h - pad.t - pad.b);
    g.strokeStyle = colour('line');
    g.strokeRect(pad.l, pad.t, w - pad.l - pad.r, h - pad.t - pad.b);
    g.fillStyle = colour('muted');
    g.font = '11px system-ui, sans-serif';
    g.fillText(`x ∈ [${x0}, ${x1}] rad`, pad.l, h - 8);
    g.save();
    g.translate(12, pad.t + 90);
    g.rotate(-Math.PI / 2);
    g.fillText(`x′ ∈ [${y0}, ${y1}]`, 0, 0);
    g.restore();
    g.save();
    g.beginPath();
    g.rect(pad.l, pad.t, w - pad.l - pad.r, h - pad.t - pad.b);
    g.clip();
    if (trail && trail.xs.length > 1) {
      g.strokeStyle = 'rgba(31,119,180,0.45)';
      g.beginPath();
      for (let i = 0; i < trail.xs.length; i++) {
        const X = px(trail.xs[i]);
        const Y = py(trail.ys[i]);
        if (i === 0) g.moveTo(X, Y);
        else g.lineTo(X, Y);
      }
      g.stroke();
    }
    centres.forEach(([cx, cy], i) => {
      const fresh = i >= centres.length - newest;
      if (widths) {
        g.strokeStyle = fresh ? 'rgba(214,39,40,0.6)' : 'rgba(44,160,44,0.35)';
        g.beginPath();
        g.ellipse(px(cx), py(cy), Math.abs(px(cx + widths[0]) - px(cx)), Math.abs(py(cy + widths[1]) - py(cy)), 0, 0, 2 * Math.PI);
        g.stroke();
      }
      g.fillStyle = fresh ? '#d62728' : '#2ca02c';
      g.beginPath();
      g.arc(px(cx), py(cy), 3.5, 0, 2 * Math.PI);
      g.fill();
    });
    if (state) {
      g.fillStyle = colour('fg');
      g.beginPath();
      g.arc(px(state[0]), py(state[1]), 4, 0, 2 * Math.PI);
      g.fill();
    }
    g.restore();
  }

  return { draw, el: box };
}
