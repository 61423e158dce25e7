// Reading and writing fields of a configuration object by dotted path (`controller.s.0`).
// This edits configurations only; every model lives in the wasm module.

/** The value at `path`, or undefined. */
export function getPath(obj, path) {
  return path.split('.').reduce((node, key) => (node == null ? undefined : node[key]), obj);
}

/** A deep copy of `obj` with `path` set to `value`. */
export function withPath(obj, path, value) {
  const copy = structuredClone(obj);
  const keys = path.split('.');
  let node = copy;
  for (const key of keys.slice(0, -1)) {
    if (node[key] == null || typeof node[key] !== 'object') node[key] = {};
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
