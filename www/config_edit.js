// Reading and writing fields of a configuration object by dotted path (`controller.s.0`).
// This edits configurations only; every model lives in the wasm module. Paths are data from
// links and forms, so the keys that reach an object's prototype are refused everywhere.

/** Keys that would reach `Object.prototype` through a plain object. */
export const FORBIDDEN_KEYS = new Set(['__proto__', 'constructor', 'prototype']);

/** The keys of dotted `path`; throws on an empty key or a forbidden one. */
export function keysOf(path) {
  const keys = String(path).split('.');
  for (const k of keys) {
    if (k === '' || FORBIDDEN_KEYS.has(k)) throw new Error(`"${String(path).slice(0, 80)}" is not a field path`);
  }
  return keys;
}

const own = (node, key) => node != null && typeof node === 'object' && Object.hasOwn(node, key);

/** The value at `path`, or undefined. */
export function getPath(obj, path) {
  let node = obj;
  for (const key of keysOf(path)) {
    if (!own(node, key)) return undefined;
    node = node[key];
  }
  return node;
}

/** A deep copy of `obj` with `path` set to `value` (missing groups are created). */
export function withPath(obj, path, value) {
  const keys = keysOf(path);
  const copy = structuredClone(obj);
  let node = copy;
  for (const key of keys.slice(0, -1)) {
    if (!own(node, key) || node[key] === null || typeof node[key] !== 'object') node[key] = {};
    node = node[key];
  }
  node[keys[keys.length - 1]] = value;
  return copy;
}

/** `base` with every `path: value` of `overrides` applied. */
export function applyOverrides(base, overrides) {
  return Object.entries(overrides).reduce((cfg, [path, value]) => withPath(cfg, path, value), base);
}

/** The field path a validation message names (its first word), if it is one of `paths`. */
export function fieldOfMessage(message, paths) {
  const first = String(message).split(' ')[0];
  let best = null;
  for (const p of paths) {
    if ((first === p || first.startsWith(`${p}.`)) && (!best || p.length > best.length)) best = p;
  }
  return best;
}

/** The leaf paths at which `config` differs from `base`, with their values: objects are
 * walked, arrays and scalars compared whole (the Rust twin is `lab::live::changed_paths`). */
export function diffPaths(base, config, prefix = '', out = {}) {
  for (const [k, v] of Object.entries(config ?? {})) {
    const path = prefix ? `${prefix}.${k}` : k;
    const b = base?.[k];
    if (v && typeof v === 'object' && !Array.isArray(v) && b && typeof b === 'object' && !Array.isArray(b)) diffPaths(b, v, path, out);
    else if (JSON.stringify(v) !== JSON.stringify(b)) out[path] = v;
  }
  return out;
}
