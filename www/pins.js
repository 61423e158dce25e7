// Kept runs ("Keep this run"): a copy of the charted run, drawn faded under the live
// series of every chart, with its settings listed. The pins live in the lab controller's
// state (not in the link: a link reopens one run).
import { TraceBuffer } from './trace_buffer.js';

/** Most runs kept at once; keeping another drops the oldest. */
export const MAX_PINS = 6;

/** Each pin's colour and dash, by its number (1, 2, ...): greys and soft colours of the
 * palette, told apart by their dashes too. */
const STYLES = [
  { colour: '#8a8a8a', dash: [] },
  { colour: '#CC79A7', dash: [6, 3] },
  { colour: '#56B4E9', dash: [2, 2] },
  { colour: '#E69F00', dash: [8, 3, 2, 3] },
  { colour: '#009E73', dash: [4, 4] },
  { colour: '#D55E00', dash: [1, 3] },
];

/** The style of pin number `n`. */
export function pinStyle(n) {
  return STYLES[(n - 1) % STYLES.length];
}

/** A frozen copy of `buffer` (its recorded rows only). */
export function copyBuffer(buffer) {
  const b = new TraceBuffer(buffer.names);
  b.cols = buffer.names.map((name) => Float64Array.from(buffer.get(name)));
  b.length = buffer.length;
  return b;
}

/** A pin's settings in words: the preset and each changed field, `path = value`. */
export function pinLabel(preset, overrides, laneLabel = '', liveChanges = []) {
  const shown = (v) => (typeof v === 'string' ? v : JSON.stringify(v));
  // A field changed while the run played is labelled with each change and its time, not as
  // if the run had had it from t = 0.
  const changes = Object.entries(overrides ?? {}).map(([p, v]) => {
    const live = liveChanges.filter((c) => c.path === p);
    return live.length ? `${p} = ${live.map((c) => `${shown(c.value)} from t = ${c.t.toFixed(3)} s`).join(', then ')}` : `${p} = ${shown(v)}`;
  });
  return [preset, laneLabel, ...changes].filter(Boolean).join(' · ');
}

/**
 * The pins of `state` for one chart: `[{data, colour, dash}]`, `data = fn(buffer, pin)`
 * computed once a pin and chart `key` (a kept run does not change).
 */
export function pinned(state, key, fn) {
  return (state.pins ?? []).map((p) => {
    if (!p.cache.has(key)) p.cache.set(key, fn(p.buffers[0], p));
    return { data: p.cache.get(key), colour: p.colour, dash: p.dash };
  }).filter((p) => p.data && p.data.length > 1 && p.data[0]?.length);
}
