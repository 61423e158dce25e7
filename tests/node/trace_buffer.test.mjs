// Node tests of the page's trace buffer (the worker's chunks gathered into growable columns)
// and of the phase plane's label, each against a plain form of the same result.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { TraceBuffer } from '../../www/trace_buffer.js';
import { describePlane } from '../../www/vss/phase_plane.js';

/** A small deterministic generator (the tests' own, not the crate's). */
function lcg(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

test('a buffer keeps the first chunk\'s arrays and grows a copy for the next', () => {
  const b = new TraceBuffer(['t', 'x']);
  assert.equal(b.get('t').length, 0);
  const first = { t: Float64Array.of(0, 1, 2), x: Float64Array.of(5, 6, 7) };
  assert.equal(b.append({ from: 0, rows: 3, columns: first }), 3);
  // Transferred by the worker, the first chunk's columns are the buffer's own: not copied.
  assert.equal(b.get('x').buffer, first.x.buffer);
  assert.equal(b.append({ from: 3, rows: 5, columns: { t: Float64Array.of(3, 4), x: Float64Array.of(8, 9) } }), 2);
  assert.deepEqual([...b.get('x')], [5, 6, 7, 8, 9]);
  assert.notEqual(b.get('x').buffer, first.x.buffer, 'the next chunk grows a copy');
  assert.deepEqual([...first.x], [5, 6, 7], 'the first chunk is not written to');
  // A chunk that starts inside the recorded rows adds only its new ones; one that leaves a
  // gap, or adds nothing, is refused.
  assert.equal(b.append({ from: 4, rows: 6, columns: { t: Float64Array.of(-1, 5), x: Float64Array.of(-1, 10) } }), 1);
  assert.deepEqual([...b.get('t')], [0, 1, 2, 3, 4, 5]);
  assert.equal(b.append({ from: 8, rows: 9, columns: { t: Float64Array.of(8), x: Float64Array.of(8) } }), 0);
  assert.equal(b.append({ from: 0, rows: 6, columns: { t: new Float64Array(6), x: new Float64Array(6) } }), 0);
  assert.equal(b.get('nope').length, 0);
});

test('chunks of any sizes and overlaps give the whole trace', () => {
  const rand = lcg(27);
  for (let trial = 0; trial < 200; trial++) {
    const total = 1 + Math.floor(rand() * 5000);
    const whole = Float64Array.from({ length: total }, (_, k) => k + rand());
    const b = new TraceBuffer(['x']);
    let rows = 0;
    while (rows < total) {
      // A chunk from a little before the recorded end (an overlap) to somewhere after it.
      const from = Math.max(0, rows - Math.floor(rand() * 3));
      const to = Math.min(total, rows + 1 + Math.floor(rand() * 1500));
      b.append({ from, rows: to, columns: { x: whole.slice(from, to) } });
      rows = to;
    }
    assert.equal(b.length, total);
    assert.deepEqual(b.get('x'), whole);
  }
});

/** The label as first written: every finite point gathered, then the first and the last. */
function describePlaneTextbook(caption, runs, surfaceRows, [i, j]) {
  const p = (v) => Number(v).toPrecision(3);
  const finite = (r) => Array.from(r.xs, (x, k) => [x, r.ys[k]]).filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
  const parts = runs.map((r) => {
    const pts = finite(r);
    if (!pts.length) return `${r.label}: no points`;
    const [a, b] = [pts[0], pts[pts.length - 1]];
    return `${r.label}${r.faded ? ' (kept)' : ''}: ${pts.length} points from (${p(a[0])}, ${p(a[1])}) to (${p(b[0])}, ${p(b[1])})`;
  });
  const lines = surfaceRows.filter((row) => Math.abs(row[i]) > 1e-12 || Math.abs(row[j]) > 1e-12)
    .map((row) => `${p(row[i])} x${i + 1} + ${p(row[j])} x${j + 1} = 0`);
  return `${caption}. ${parts.join('; ')}.${lines.length ? ` Switching line${lines.length > 1 ? 's' : ''}: ${lines.join(', ')}.` : ''}`;
}

test('the phase plane\'s label counts the finite points as the textbook form does', () => {
  const rand = lcg(126);
  const value = () => {
    const u = rand();
    if (u < 0.05) return NaN;
    if (u < 0.08) return u < 0.065 ? Infinity : -Infinity;
    return 20 * rand() - 10;
  };
  for (let trial = 0; trial < 300; trial++) {
    const runs = Array.from({ length: 1 + Math.floor(rand() * 5) }, (_, r) => {
      const n = Math.floor(rand() * 40);
      // ys may be shorter than xs: the missing points are not finite.
      const m = rand() < 0.2 ? Math.floor(rand() * n) : n;
      return { label: `law ${r}`, faded: rand() < 0.3, xs: Float64Array.from({ length: n }, value), ys: Float64Array.from({ length: m }, value) };
    });
    const rows = [[1, 0.5, 0], [0, 1e-13, 2]];
    const pair = [0, 1];
    assert.equal(describePlane('Phase plane', runs, rows, pair), describePlaneTextbook('Phase plane', runs, rows, pair));
  }
});
