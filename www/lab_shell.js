// What every lab's page shares: the element helper, the toolbar, the lane/overlay choices,
// validation against the wasm module with the message beside its field, and loading a
// preset with the URL's overrides.
import { applyOverrides, fieldOfMessage } from './config_edit.js';

/** `document.createElement(tag)` with `props` assigned and `children` appended. */
export function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

/** Preset picker, Play, Reset, Instant, speed, status, plus `extra` controls; the preset
 * description and the general error line under it. */
export function makeToolbar({ presets, speeds, extra = [] }) {
  const presetSelect = el('select', { id: 'preset', title: 'preset' });
  for (const p of presets) presetSelect.append(el('option', { value: p.name, textContent: p.name, title: p.description }));
  const playBtn = el('button', { id: 'play', type: 'button', textContent: '▶ Play' });
  const resetBtn = el('button', { id: 'reset', type: 'button', textContent: '⟲ Reset' });
  const instantBtn = el('button', { id: 'instant', type: 'button', textContent: 'Instant' });
  const speedSelect = el('select', { id: 'speed', title: 'playback speed, times real time' });
  for (const s of speeds) speedSelect.append(el('option', { value: String(s), textContent: `×${s}` }));
  speedSelect.value = '1';
  const status = el('span', { id: 'status', className: 'status' });
  const toolbar = el('div', { className: 'toolbar' }, el('label', {}, 'Preset ', presetSelect), playBtn, resetBtn,
    instantBtn, el('label', {}, 'Speed ', speedSelect), ...extra, status);
  const description = el('p', { id: 'preset-description', className: 'description' });
  const generalError = el('p', { className: 'general-error', id: 'config-error', role: 'alert' });
  return { presetSelect, playBtn, resetBtn, instantBtn, speedSelect, status, toolbar, description, generalError };
}

/** Checkboxes with colour swatches (the ABS lanes, the VSS overlays); `onChange(kinds)`. */
export function makeChoices({ legend, options, colours, selected, onChange }) {
  const box = el('fieldset', { className: 'lanes', id: 'lanes' }, el('legend', { textContent: legend }));
  const boxes = new Map();
  const chosen = () => options.map(([k]) => k).filter((k) => boxes.get(k).checked);
  for (const [kind, label] of options) {
    const input = el('input', { type: 'checkbox', value: kind, checked: selected.includes(kind) });
    input.addEventListener('change', () => onChange(chosen()));
    boxes.set(kind, input);
    const swatch = el('span', { className: 'swatch' });
    swatch.style.background = colours[kind];
    box.append(el('label', { className: 'lane-choice' }, input, swatch, label));
  }
  return { box, set(kinds) { for (const [k, input] of boxes) input.checked = kinds.includes(k); } };
}

/** Validation through the wasm module; a message goes beside the field it names, or to the
 * general error line. `check(candidate, path)` is true when the candidate is valid;
 * `accept(candidate, path)` also hands a valid one to `onAccept`. */
export function makeValidation({ wasm, panel, generalError, onAccept = () => {} }) {
  function showError(path, message) {
    const target = fieldOfMessage(message, panel.paths) ?? path;
    if (!panel.setError(target, message)) generalError.textContent = message;
  }
  function clearErrors() {
    panel.clearErrors();
    generalError.textContent = '';
  }
  function check(candidate, path) {
    try {
      wasm.validate(candidate);
    } catch (e) {
      showError(path, e.message);
      return false;
    }
    clearErrors();
    return true;
  }
  function accept(candidate, path) {
    if (!check(candidate, path)) return false;
    onAccept(candidate);
    return true;
  }
  return { showError, clearErrors, check, accept };
}

/** Preset `name` of `list` with `keep` applied: `{config, overrides}`, or the bare preset
 * (and a message) when the link's settings are not valid. */
export function presetConfig({ wasm, list, name, keep, showError }) {
  const base = list.find((p) => p.name === name).config;
  const candidate = applyOverrides(base, keep);
  try {
    wasm.validate(candidate);
    return { config: candidate, overrides: { ...keep } };
  } catch (e) {
    showError('', `The link's settings were not valid, so the preset is shown: ${e.message}`);
    return { config: base, overrides: {} };
  }
}

/** A number for the summary tables: integers as they are, others to `digits` figures. */
export function fmt(v, digits = 4) {
  if (v === null || v === undefined || Number.isNaN(v)) return '—';
  if (typeof v !== 'number') return String(v);
  if (Number.isInteger(v)) return String(v);
  return Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(3) : v.toPrecision(digits);
}
