// A parameter panel: one labelled input per field spec, with units and an error line that
// shows the validation message beside the field it names.
import { getPath } from './config_edit.js';

/**
 * Field spec: `{path, label, unit?, kind: 'number' | 'integer' | 'optional' | 'select',
 * options?: [[value, text]], title?, visible?: (config) => bool}`. `optional` is a number that
 * may be left empty for `null` (no limit).
 */
function parseField(spec, text) {
  if (spec.kind === 'select') return { value: text };
  const t = text.trim();
  if (spec.kind === 'optional' && t === '') return { value: null };
  const v = Number(t);
  if (t === '' || !Number.isFinite(v)) {
    return { error: `${spec.path} must be a number, got "${text}"` };
  }
  if (spec.kind === 'integer' && !Number.isInteger(v)) {
    return { error: `${spec.path} must be a whole number, got ${t}` };
  }
  return { value: v };
}

function formatValue(spec, value) {
  if (value === null || value === undefined) return '';
  return String(value);
}

/** Builds the panel in `container`; `onChange(path, value)` gets every parsed entry. */
export function buildPanel(container, groups, onChange) {
  const fields = new Map();
  for (const group of groups) {
    const fieldset = document.createElement('fieldset');
    const legend = document.createElement('legend');
    legend.textContent = group.title;
    fieldset.append(legend);
    for (const spec of group.fields) {
      const row = document.createElement('label');
      row.className = 'field';
      row.dataset.path = spec.path;
      if (spec.title) row.title = spec.title;
      const name = document.createElement('span');
      name.className = 'name';
      name.innerHTML = spec.label;
      let input;
      if (spec.kind === 'select') {
        input = document.createElement('select');
        for (const [value, text] of spec.options) {
          const opt = document.createElement('option');
          opt.value = value;
          opt.textContent = text;
          input.append(opt);
        }
      } else {
        input = document.createElement('input');
        input.type = 'text';
        input.inputMode = 'decimal';
        input.spellcheck = false;
        if (spec.kind === 'optional') input.placeholder = 'none';
      }
      input.name = spec.path;
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.innerHTML = spec.unit ?? '';
      const error = document.createElement('span');
      error.className = 'error';
      error.setAttribute('role', 'alert');
      row.append(name, input, unit, error);
      fieldset.append(row);
      let timer = null;
      const commit = () => {
        clearTimeout(timer);
        const parsed = parseField(spec, input.value);
        if (parsed.error) setError(spec.path, parsed.error);
        else onChange(spec.path, parsed.value);
      };
      input.addEventListener('change', commit);
      if (spec.kind !== 'select') {
        input.addEventListener('input', () => {
          clearTimeout(timer);
          timer = setTimeout(commit, 350);
        });
      }
      fields.set(spec.path, { spec, row, input, error });
    }
    container.append(fieldset);
  }

  function setError(path, message) {
    const f = fields.get(path);
    if (!f) return false;
    f.error.textContent = message;
    f.row.classList.add('invalid');
    return true;
  }

  function clearErrors() {
    for (const f of fields.values()) {
      f.error.textContent = '';
      f.row.classList.remove('invalid');
    }
  }

  /** Shows the values of `config`, except in fields that hold an invalid entry. */
  function refresh(config) {
    for (const { spec, row, input } of fields.values()) {
      row.hidden = spec.visible ? !spec.visible(config) : false;
      if (row.classList.contains('invalid') || document.activeElement === input) continue;
      input.value = formatValue(spec, getPath(config, spec.path));
    }
  }

  return { setError, clearErrors, refresh, paths: [...fields.keys()] };
}
