// The road view: one lane per controller on the same road, the cars moving in real time,
// skid marks where a wheel locks, each stopping point marked, and the ideal distance.
import { colour } from '../theme.js';
import { fitCanvas, makeCanvas } from '../canvas.js';

const SURFACE_COLOURS = {
  asphalt_dry: '#8a8f96', asphalt_wet: '#5f7386', concrete_dry: '#b3b1aa', cobblestone_dry: '#9b8672',
  cobblestone_wet: '#6f6357', snow: '#e8eef4', ice: '#cfe8f7', table: '#a0a8b0',
};

function niceStep(span) {
  const raw = span / 8;
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
}

/** A canvas in `host`; `draw(lanes, road)` with lanes `[{label, colour, x, stop, skids}]`. */
export function makeRoadView(host) {
  const canvas = makeCanvas(host, 'road', 'road', 'road view: each controller braking in its lane');
  let span = 50;

  function draw(lanes, road) {
    const w = Math.max(320, canvas.clientWidth || 800);
    const laneH = 34;
    const top = 18;
    const h = top + laneH * lanes.length + 26;
    const g = fitCanvas(canvas, w, h, true);
    const left = 118;
    const right = w - 12;
    // The scale grows to hold the longest stop and the ideal distance, never shrinks in a run.
    const want = Math.max(road.ideal_distance_m, ...lanes.map((l) => l.stop ?? l.x)) * 1.08;
    if (want > span || want < span / 3) span = Math.max(10, want);
    const px = (x) => left + ((right - left) * x) / span;
    // Labels drawn so far, [x0, y0, x1, y1] in css px: a label that would overlap one is left
    // out (a short segment's name, a scale mark under the ideal's label).
    const placed = [];
    // `shift`: a label that would overlap moves right past the one it meets instead.
    const label = (text, x, y, shift = false) => {
      const width = g.measureText(text).width;
      const hit = (x0) => placed.find((p) => x0 < p[2] && p[0] < x0 + width && y - 10 < p[3] && p[1] < y + 2);
      let other = hit(x);
      if (other && shift) {
        x = other[2] + 6;
        other = hit(x);
      }
      if (other) return;
      placed.push([x, y - 10, x + width, y + 2]);
      g.fillText(text, x, y);
    };
    const idealText = `ideal ${road.ideal_distance_m.toFixed(1)} m`;
    g.font = '11px system-ui, sans-serif';
    const idealX = Math.min(px(road.ideal_distance_m) + 4, right - 80);
    const idealY = top + laneH * lanes.length + 12;
    // Road surface segments.
    road.segments.forEach((s, i) => {
      const x0 = px(s.from_m);
      const x1 = i + 1 < road.segments.length ? px(road.segments[i + 1].from_m) : right;
      g.fillStyle = SURFACE_COLOURS[s.name] ?? '#a0a8b0';
      g.fillRect(x0, top, Math.max(0, Math.min(x1, right) - x0), laneH * lanes.length);
      g.fillStyle = colour('fg');
      g.font = '11px system-ui, sans-serif';
      label(s.name.replace('_', ' '), x0 + 4, top - 5, true);
    });
    // The ideal's label first, so that the scale gives way to it.
    g.fillStyle = '#b42318';
    label(idealText, idealX, idealY);
    // Distance scale.
    const step = niceStep(span);
    g.strokeStyle = 'rgba(255,255,255,0.5)';
    g.fillStyle = colour('fg');
    g.font = '11px system-ui, sans-serif';
    for (let d = 0; d <= span; d += step) {
      const x = px(d);
      g.beginPath();
      g.moveTo(x, top);
      g.lineTo(x, top + laneH * lanes.length);
      g.stroke();
      label(`${d} m`, x - 8, h - 8);
    }
    lanes.forEach((lane, i) => {
      const y = top + i * laneH;
      g.fillStyle = colour('fg');
      g.font = '12px system-ui, sans-serif';
      g.fillText(lane.label, 6, y + laneH / 2 + 4);
      g.strokeStyle = 'rgba(255,255,255,0.8)';
      g.setLineDash([8, 8]);
      g.beginPath();
      g.moveTo(left, y + laneH);
      g.lineTo(right, y + laneH);
      g.stroke();
      g.setLineDash([]);
      // Skid marks where the wheel was locked.
      g.fillStyle = 'rgba(20,20,20,0.75)';
      for (const [a, b] of lane.skids) g.fillRect(px(a), y + laneH / 2 + 5, Math.max(1, px(b) - px(a)), 3);
      // The car.
      const cx = px(lane.x);
      g.fillStyle = lane.colour;
      g.fillRect(cx - 16, y + 8, 16, laneH - 16);
      g.fillStyle = '#222';
      g.fillRect(cx - 14, y + 5, 4, 3);
      g.fillRect(cx - 6, y + 5, 4, 3);
      g.fillRect(cx - 14, y + laneH - 8, 4, 3);
      g.fillRect(cx - 6, y + laneH - 8, 4, 3);
      if (lane.stop !== null) {
        g.fillStyle = lane.colour;
        g.fillRect(px(lane.stop), y + 3, 2, laneH - 6);
        g.fillStyle = colour('fg');
        g.font = 'bold 12px system-ui, sans-serif';
        g.fillText(`${lane.stop.toFixed(1)} m`, Math.min(px(lane.stop) + 5, right - 48), y + 14);
      }
    });
    // The ideal (physical-limit) distance.
    const xi = px(road.ideal_distance_m);
    g.strokeStyle = '#b42318';
    g.setLineDash([4, 3]);
    g.beginPath();
    g.moveTo(xi, top - 2);
    g.lineTo(xi, top + laneH * lanes.length + 2);
    g.stroke();
    g.setLineDash([]);
    // For tests: the labels' boxes.
    canvas.dataset.labels = JSON.stringify(placed.map((b) => b.map(Math.round)));
  }

  return { canvas, draw, reset() { span = 50; } };
}
