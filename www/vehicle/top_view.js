// The top-down view of the vehicle lab: the lanes race side by side, a strip of the road each
// (its friction regions, ISO 3888-2's cones and path), with the lane's path and its car's
// outline and wheels (the front ones turned) at the instant its run has reached. The scale fits
// every path, is the same in every strip and never shrinks within a run.
import { colour } from '../theme.js';
import { fitCanvas, makeCanvas } from '../canvas.js';

/** The fill of a region by its friction scale (1: dry asphalt; toward 0: ice). */
export function regionFill(scale) {
  const s = Math.max(0, Math.min(1, scale));
  // Dry: road grey; slippery: pale blue.
  const mix = (a, b) => Math.round(b + (a - b) * s);
  return `rgb(${mix(138, 207)}, ${mix(143, 232)}, ${mix(150, 247)})`;
}

/** A canvas in `host`; `draw(cars, info)` with cars `[{label, colour, xs, ys, regions?, pose:
 * {x, y, psi, delta}}]` (each lane's own road, else the charted run's) and the charted run's
 * `info` (regions, cones, lane_path, car). */
export function makeTopView(host) {
  const canvas = makeCanvas(host, 'top-view', 'road top-view', 'top-down view of the road and the car');
  let box = null;

  function grow(b, x, y) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    b[0] = Math.min(b[0], x);
    b[1] = Math.max(b[1], x);
    b[2] = Math.min(b[2], y);
    b[3] = Math.max(b[3], y);
  }

  function draw(cars, info) {
    const w = Math.max(320, canvas.clientWidth || 800);
    const car = info.car;
    // What must be seen: every path, the cones, a car length around the start.
    const want = [-car.length, car.length, -car.width * 2, car.width * 2];
    for (const c of cars) for (let i = 0; i < c.xs.length; i += 4) grow(want, c.xs[i], c.ys[i]);
    for (const c of cars) grow(want, c.pose.x, c.pose.y);
    for (const [x, y] of info.cones ?? []) grow(want, x, y);
    if (!box) box = [...want];
    for (let k = 0; k < 4; k++) box[k] = k % 2 ? Math.max(box[k], want[k]) : Math.min(box[k], want[k]);
    const pad = 3;
    const [x0, x1, y0, y1] = [box[0] - pad, box[1] + pad, box[2] - pad, box[3] + pad];
    // The lanes race side by side: one strip of the road each, stacked, the same scale.
    const n = Math.max(1, cars.length);
    const stripH = Math.round(Math.min(360, Math.max(120, (w * 0.38) / Math.sqrt(n))));
    const h = stripH * n;
    const g = fitCanvas(canvas, w, h, true);
    const scale = Math.min(w / (x1 - x0), stripH / (y1 - y0));
    const cx = (w - scale * (x1 - x0)) / 2;
    const px = (x) => cx + (x - x0) * scale;
    g.fillStyle = colour('bg');
    g.fillRect(0, 0, w, h);
    cars.forEach((c, lane) => {
      // x to the right, y up (the road frame's left is up on screen), in this lane's strip.
      const top = lane * stripH + (stripH - scale * (y1 - y0)) / 2;
      const py = (y) => top + (y1 - y) * scale;
      for (const r of c.regions ?? info.regions ?? []) {
        const a = Math.max(r.x[0], x0), b = Math.min(r.x[1], x1);
        const lo = Math.max(r.y[0], y0), hi = Math.min(r.y[1], y1);
        if (b <= a || hi <= lo) continue;
        g.fillStyle = regionFill(r.scale);
        g.fillRect(px(a), py(hi), (b - a) * scale, (hi - lo) * scale);
      }
      // A grid line every 10 m.
      g.strokeStyle = 'rgba(255,255,255,0.35)';
      g.lineWidth = 1;
      for (let x = Math.ceil(x0 / 10) * 10; x <= x1; x += 10) {
        g.beginPath();
        g.moveTo(px(x), py(y1));
        g.lineTo(px(x), py(y0));
        g.stroke();
      }
      if (info.lane_path) {
        g.strokeStyle = 'rgba(255,255,255,0.9)';
        g.setLineDash([6, 5]);
        g.beginPath();
        info.lane_path.forEach(([x, y], i) => (i ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
        g.stroke();
        g.setLineDash([]);
      }
      g.fillStyle = '#f28e2b';
      for (const [x, y] of info.cones ?? []) {
        g.beginPath();
        g.arc(px(x), py(y), Math.max(2, 0.25 * scale), 0, 2 * Math.PI);
        g.fill();
      }
      g.strokeStyle = c.colour;
      g.lineWidth = 2;
      g.beginPath();
      for (let i = 0; i < c.xs.length; i++) (i ? g.lineTo(px(c.xs[i]), py(c.ys[i])) : g.moveTo(px(c.xs[i]), py(c.ys[i])));
      g.stroke();
      drawCar(g, car, c.pose, c.colour, px, py, scale);
      g.fillStyle = colour('fg');
      g.font = '12px system-ui, sans-serif';
      if (n > 1) g.fillText(c.label, 6, lane * stripH + 14);
      if (lane > 0) {
        g.strokeStyle = colour('fg');
        g.beginPath();
        g.moveTo(0, lane * stripH + 0.5);
        g.lineTo(w, lane * stripH + 0.5);
        g.stroke();
      }
    });
    g.fillStyle = colour('fg');
    g.font = '11px system-ui, sans-serif';
    g.fillText(`10 m grid · ${Math.round(x1 - x0)} m across`, 6, h - 6);
    canvas.dataset.span = String(Math.round(x1 - x0));
    canvas.dataset.lanes = String(n);
  }

  return { canvas, draw, reset() { box = null; } };
}

/** The car's outline and wheels at `pose` (rotated by psi; the front wheels by psi + delta). */
function drawCar(g, car, pose, fill, px, py, scale) {
  const { x, y, psi, delta } = pose;
  const c = Math.cos(psi), s = Math.sin(psi);
  const at = (bx, by) => [px(x + bx * c - by * s), py(y + bx * s + by * c)];
  const rear = -(car.length - car.a - car.b) / 2 - car.b;
  const front = rear + car.length;
  const half = car.width / 2;
  g.fillStyle = fill;
  g.globalAlpha = 0.85;
  g.beginPath();
  [[front, half], [front, -half], [rear, -half], [rear, half]].forEach(([bx, by], i) => {
    const [u, v] = at(bx, by);
    if (i) g.lineTo(u, v);
    else g.moveTo(u, v);
  });
  g.closePath();
  g.fill();
  g.globalAlpha = 1;
  // Wheels: a line one wheel diameter long at each corner.
  g.strokeStyle = '#111';
  g.lineWidth = Math.max(2, 0.2 * scale);
  const wheels = [[car.a, car.track_front / 2, delta], [car.a, -car.track_front / 2, delta], [-car.b, car.track_rear / 2, 0], [-car.b, -car.track_rear / 2, 0]];
  for (const [wx, wy, d] of wheels) {
    const r = car.wheel_radius;
    const dc = Math.cos(d), ds = Math.sin(d);
    const [ax, ay] = at(wx + r * dc, wy + r * ds);
    const [bx, by] = at(wx - r * dc, wy - r * ds);
    g.beginPath();
    g.moveTo(ax, ay);
    g.lineTo(bx, by);
    g.stroke();
  }
}
