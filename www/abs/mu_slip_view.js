// The mu-slip curve of the current surface with the operating point and its recent trail:
// a plot uPlot does not do (a curve plus a moving point with a fading trail).
import { colour } from '../theme.js';
import { fitCanvas } from '../canvas.js';

export function makeMuSlipView(host) {
  const box = document.createElement('figure');
  box.className = 'chart';
  const title = document.createElement('figcaption');
  title.className = 'caption';
  title.textContent = 'μ–slip curve of the current surface, operating point and trail (dashed blue: the fitted curve)';
  const canvas = document.createElement('canvas');
  canvas.id = 'mu-slip';
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'μ–slip curve: no surface yet');
  box.append(title, canvas);
  host.append(box);

  /** `fitted`: the identification's fitted curve `{slip, mu, optimum_slip}` from Rust, or null. */
  function draw(segment, trail, fitted) {
    const w = Math.max(260, box.clientWidth - 8 || 400);
    const h = 170;
    const g = fitCanvas(canvas, w, h);
    if (!segment) return;
    const l = 44, r = w - 10, t = 8, b = h - 26;
    const muMax = Math.max(0.2, ...segment.mu) * 1.1;
    const X = (s) => l + (r - l) * s;
    const Y = (m) => b - ((b - t) * m) / muMax;
    g.strokeStyle = colour('line');
    g.fillStyle = colour('muted');
    g.font = '11px system-ui, sans-serif';
    for (let s = 0; s <= 1.0001; s += 0.2) {
      g.beginPath(); g.moveTo(X(s), t); g.lineTo(X(s), b); g.stroke();
      g.fillText(s.toFixed(1), X(s) - 8, h - 12);
    }
    for (let m = 0; m <= muMax; m += muMax > 0.6 ? 0.2 : 0.05) {
      g.beginPath(); g.moveTo(l, Y(m)); g.lineTo(r, Y(m)); g.stroke();
      g.fillText(m.toFixed(2), 6, Y(m) + 4);
    }
    g.fillText('slip λ', r - 36, h - 12);
    g.strokeStyle = colour('fg');
    g.lineWidth = 1.5;
    g.beginPath();
    segment.slip.forEach((s, i) => (i ? g.lineTo(X(s), Y(segment.mu[i])) : g.moveTo(X(s), Y(segment.mu[i]))));
    g.stroke();
    g.lineWidth = 1;
    // The optimum.
    g.strokeStyle = '#2ca02c';
    g.setLineDash([3, 3]);
    g.beginPath(); g.moveTo(X(segment.peak_slip), t); g.lineTo(X(segment.peak_slip), b); g.stroke();
    g.setLineDash([]);
    if (fitted) {
      // The curve the identification has fitted so far, and its optimum.
      g.strokeStyle = '#1f77b4';
      g.lineWidth = 1.5;
      g.setLineDash([6, 3]);
      g.beginPath();
      fitted.slip.forEach((s, i) => {
        const y = Y(Math.max(0, Math.min(muMax, fitted.mu[i])));
        return i ? g.lineTo(X(s), y) : g.moveTo(X(s), y);
      });
      g.stroke();
      g.lineWidth = 1;
      g.beginPath(); g.moveTo(X(fitted.optimum_slip), t); g.lineTo(X(fitted.optimum_slip), b); g.stroke();
      g.setLineDash([]);
      g.fillStyle = '#1f77b4';
      g.fillText(`fitted λ* = ${fitted.optimum_slip.toFixed(3)}`, X(fitted.optimum_slip) + 4, t + 12);
    }
    // The trail, older points fainter, and the operating point.
    trail.forEach(([s, m], i) => {
      g.fillStyle = `rgba(214,39,40,${(0.1 + (0.6 * i) / trail.length).toFixed(3)})`;
      g.fillRect(X(s) - 1.5, Y(m) - 1.5, 3, 3);
    });
    const last = trail[trail.length - 1];
    if (last) {
      g.fillStyle = '#d62728';
      g.beginPath(); g.arc(X(last[0]), Y(last[1]), 5, 0, 2 * Math.PI); g.fill();
    }
    canvas.setAttribute('aria-label', describeMuSlip(segment, last, fitted));
  }
  return { canvas, draw };
}

/** The μ-slip figure in words: the curve's peak, the operating point and the fitted optimum. */
export function describeMuSlip(segment, last, fitted) {
  const p = (v) => Number(v).toFixed(3);
  const peak = Math.max(...segment.mu);
  return `μ–slip curve of the current surface: μ rises to its peak ${p(peak)} at slip ${p(segment.peak_slip)} and falls to ${p(segment.mu[segment.mu.length - 1])} at slip ${p(segment.slip[segment.slip.length - 1])}.`
    + (last ? ` The operating point is at slip ${p(last[0])}, μ ${p(last[1])}.` : '')
    + (fitted ? ` The fitted curve's optimum slip is ${p(fitted.optimum_slip)}.` : '');
}
