// The parameter panel, built from the lab's schema (wasm `schema()`): one labelled input per
// field of a panel group, with its unit, shown only where the settings use it, and an error
// line that shows the validation message beside the field it names. A field the schema gives
// a `slider` has a range control under its box; the lab's `key` knobs come first and the
// other groups fold under "More".
import { getPath } from './config_edit.js';

/** Positions of a range control, end to end: arrow keys move one (half a per cent of the
 * span), Page Up and Page Down a tenth. */
export const SLIDER_STEPS = 200;

/** The position (0 to SLIDER_STEPS) of `value` on `slider` ({min, max, log}), clamped to
 * its ends, and whether the value lies beyond them. */
export function sliderPosition(slider, value) {
  const { min, max, log } = slider;
  const v = Number(value);
  const f = log ? Math.log(v / min) / Math.log(max / min) : (v - min) / (max - min);
  const beyond = !Number.isFinite(f) || f < -1e-9 || f > 1 + 1e-9;
  const clamped = Number.isFinite(f) ? Math.min(1, Math.max(0, f)) : (v > max ? 1 : 0);
  return { position: Math.round(clamped * SLIDER_STEPS), beyond };
}

/** The value at `position` of `slider`, to three significant digits (whole for an integer
 * field), and exactly an end at the ends. */
export function sliderValue(slider, position, kind = 'number') {
  const { min, max, log } = slider;
  const f = Math.min(1, Math.max(0, position / SLIDER_STEPS));
  let v = f === 0 ? min : f === 1 ? max : log ? min * (max / min) ** f : min + (max - min) * f;
  if (f > 0 && f < 1) v = Number(v.toPrecision(3));
  return kind === 'integer' ? Math.round(v) : v;
}

/** `document.createElement(tag)` with `props` assigned and `children` appended. */
export function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

/** A label with `_x` / `_{xy}` subscripts (`γ_f`, `u_max`) as text and <sub> nodes. */
export function labelNodes(text) {
  const out = [];
  const re = /_(\{[^}]*\}|[A-Za-z0-9*]+)/g;
  let last = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    out.push(document.createTextNode(text.slice(last, m.index)));
    out.push(el('sub', { textContent: m[1].replace(/^\{|\}$/g, '') }));
    last = m.index + m[0].length;
  }
  out.push(document.createTextNode(text.slice(last)));
  return out;
}

/** True when `field` is in use in `config` (any list of its conditions holds in full). */
export function inUse(field, config) {
  const when = field.used_when ?? [];
  return when.length === 0 || when.some((all) => all.every((c) => {
    const v = getPath(config, c.path);
    return c.min_len !== undefined ? Array.isArray(v) && v.length >= c.min_len : (c.one_of ?? []).some((o) => o === v);
  }));
}

/** The value `text` of number field `field` moved by `steps` steps up (`dir` 1) or down
 * (-1): a step of 1 for an integer, else a tenth of the value's order of magnitude (0.1 at
 * 0), kept within the field's bounds; null when the text is not a number. */
export function stepValue(field, text, dir, steps = 1) {
  const v = Number(String(text).trim());
  if (String(text).trim() === '' || !Number.isFinite(v)) return null;
  const step = field.kind === 'integer' ? 1 : v === 0 ? 0.1 : 10 ** (Math.floor(Math.log10(Math.abs(v))) - 1);
  let next = Number((v + dir * steps * step).toPrecision(12));
  if (field.min !== undefined) next = Math.max(next, field.min);
  if (field.max !== undefined) next = Math.min(next, field.max);
  return field.kind === 'integer' ? Math.round(next) : next;
}

/** The value typed into `input` for `field`, or `{error}`. */
export function parseEntry(field, text) {
  const t = text.trim();
  switch (field.kind) {
    case 'select':
    case 'text':
      return { value: text };
    case 'bool':
      return { value: text === 'true' };
    case 'json':
      try {
        return { value: JSON.parse(t) };
      } catch (e) {
        return { error: `${field.path} is not valid JSON: ${e.message}` };
      }
    default: {
      if (field.kind === 'optional' && t === '') return { value: null };
      const v = Number(t);
      if (t === '' || !Number.isFinite(v)) return { error: `${field.path} must be a number, got "${text.slice(0, 40)}"` };
      if (field.kind === 'integer' && !Number.isInteger(v)) return { error: `${field.path} must be a whole number, got ${t}` };
      return { value: v };
    }
  }
}

function shown(field, value) {
  if (value === null || value === undefined) return field.kind === 'json' ? 'null' : '';
  if (field.kind === 'json') return JSON.stringify(value);
  return String(value);
}

/** Builds the panel in `container` from `fields`; `onChange(path, value, {push})` gets
 * every entry (`push` false for the moves of a drag after its first, which replace the
 * link's history entry instead of adding one). `busy()` tells whether the last change is
 * still owed an answer: a drag sends its newest value once it is not, so the runs follow
 * the slider without a queue. `more` opens the folded settings at the start;
 * `onMore(open)` hears the fold. */
export function buildPanel(container, fields, onChange, { busy = () => false, more = false, onMore = null } = {}) {
  const rows = new Map();
  const groups = new Map();
  const shownFields = fields.filter((x) => x.group);
  const keyBox = el('fieldset', { className: 'key-knobs' }, el('legend', { textContent: 'Key knobs' }));
  const moreBox = el('details', { className: 'more', open: more }, el('summary', { textContent: 'More' }));
  if (shownFields.some((f) => f.key)) container.append(keyBox, moreBox);
  moreBox.addEventListener('toggle', () => onMore?.(moreBox.open));
  const home = shownFields.some((f) => f.key) ? moreBox : container;
  const keyGroups = new Map();
  for (const f of shownFields) {
    if (!f.key && !groups.has(f.group)) {
      const fs = el('fieldset', {}, el('legend', { textContent: f.group }));
      groups.set(f.group, fs);
      home.append(fs);
    }
    let input;
    if (f.kind === 'select' || f.kind === 'bool') {
      input = el('select');
      for (const o of f.options ?? []) input.append(el('option', { value: String(o.value), textContent: o.label }));
    } else {
      input = el('input', { type: 'text', spellcheck: false });
      if (f.kind === 'json') input.className = 'json';
      else input.inputMode = 'decimal';
      if (f.kind === 'optional') input.placeholder = 'none';
      if (f.min !== undefined) input.dataset.min = String(f.min);
      if (f.max !== undefined) input.dataset.max = String(f.max);
    }
    input.name = f.path;
    const name = el('span', { className: 'name' }, ...labelNodes(f.label));
    // The message beside the field, tied to its input (the page's one live region, the
    // status line, announces it).
    const error = el('span', { className: 'error', id: `error-${f.path.replace(/[^A-Za-z0-9_-]/g, '-')}` });
    input.setAttribute('aria-describedby', error.id);
    // While a run plays, a live field changes it from the current state; any other restarts
    // it, and says so beside the field.
    const restart = el('span', { className: 'restart-note', textContent: 'restarts' });
    restart.title = 'changing this while the run plays restarts it from t = 0';
    const live = f.live ? ' Takes effect at once from the current state while the run plays.' : ' Changing it while the run plays restarts the run.';
    const row = el('label', { className: f.kind === 'json' ? 'field wide' : 'field', title: `${f.help ?? ''}${live}`.trim() },
      name, input, el('span', { className: 'unit', textContent: f.unit ?? '' }), restart, error);
    row.dataset.path = f.path;
    row.dataset.live = f.live ? '1' : '0';
    if (f.key) {
      // The key knobs under their groups' names, so that "amplitude" says whose.
      if (!keyGroups.has(f.group)) {
        const g = el('div', { className: 'key-group' }, el('p', { className: 'key-group-name', textContent: f.group }));
        keyGroups.set(f.group, g);
        keyBox.append(g);
      }
      keyGroups.get(f.group).append(row);
    } else {
      groups.get(f.group).append(row);
    }
    const slider = f.slider ? rangeControl(f, input, onChange, busy) : null;
    if (slider) row.after(slider.box);
    let timer = null;
    const commit = () => {
      clearTimeout(timer);
      const parsed = parseEntry(f, input.value);
      if (parsed.error) setError(f.path, parsed.error);
      else onChange(f.path, parsed.value);
    };
    input.addEventListener('change', commit);
    if (['number', 'integer', 'optional'].includes(f.kind)) {
      // Up and Down step a focused number (Shift: ten steps), within the field's bounds.
      input.addEventListener('keydown', (ev) => {
        if (ev.key !== 'ArrowUp' && ev.key !== 'ArrowDown') return;
        const next = stepValue(f, input.value, ev.key === 'ArrowUp' ? 1 : -1, ev.shiftKey ? 10 : 1);
        if (next === null) return;
        ev.preventDefault();
        input.value = String(next);
        commit();
      });
    }
    if (input.tagName === 'INPUT' && f.kind !== 'json') {
      input.addEventListener('input', () => {
        clearTimeout(timer);
        timer = setTimeout(commit, 350);
      });
    }
    rows.set(f.path, { field: f, row, input, error, slider });
  }

  function setError(path, message) {
    const r = rows.get(path);
    if (!r || r.row.hidden) return false;
    r.error.textContent = message;
    r.row.classList.add('invalid');
    r.input.setAttribute('aria-invalid', 'true');
    // A message beside a folded field unfolds it.
    if (moreBox.contains(r.row)) moreBox.open = true;
    return true;
  }

  function clearErrors() {
    for (const r of rows.values()) {
      r.error.textContent = '';
      r.row.classList.remove('invalid');
      r.input.removeAttribute('aria-invalid');
    }
  }

  /** Shows the values of `config`, except in fields that hold an invalid entry or the focus. */
  function refresh(config) {
    for (const { field, row, input, slider } of rows.values()) {
      row.hidden = !inUse(field, config);
      if (slider) {
        slider.box.hidden = row.hidden;
        slider.show(getPath(config, field.path));
      }
      // A box being typed in, or whose slider is being dragged, keeps what it shows.
      if (row.classList.contains('invalid') || document.activeElement === input || slider?.holding()) continue;
      input.value = shown(field, getPath(config, field.path));
    }
    for (const fs of [...groups.values(), ...keyGroups.values(), keyBox]) fs.hidden = [...fs.querySelectorAll('.field')].every((r) => r.hidden);
  }

  return {
    setError,
    clearErrors,
    refresh,
    paths: [...rows.keys()],
    setMore(open) { moreBox.open = open; },
  };
}

/** The range control of number field `f` beside its box `input`: dragging writes the box
 * and sends the value (one change in flight at a time, the newest value last); the end of
 * the drag sends the final one. */
function rangeControl(f, input, onChange, busy) {
  const range = el('input', { type: 'range', min: 0, max: SLIDER_STEPS, step: 1 });
  range.name = `${f.path}.slider`;
  const plain = f.label.replace(/[_{}]/g, '');
  range.setAttribute('aria-label', `${plain}${f.unit ? `, ${f.unit}` : ''}: slider${f.slider.log ? ' (logarithmic)' : ''}`);
  const box = el('div', { className: 'slider' }, range);
  box.dataset.path = f.path;
  const ends = (v) => `${v}${f.unit ? ` ${f.unit}` : ''}`;
  range.title = `${ends(f.slider.min)} to ${ends(f.slider.max)}${f.slider.log ? ', logarithmic' : ''}`;
  let dragging = false;
  let first = true;
  let owed = null; // the newest value of the drag, not yet sent
  let scheduled = false;
  let released = false;
  const describe = (value) => {
    if (value === null || value === undefined) {
      range.setAttribute('aria-valuetext', 'none');
      box.classList.add('beyond');
      return;
    }
    const { beyond } = sliderPosition(f.slider, value);
    range.setAttribute('aria-valuetext', `${ends(value)}${beyond ? ' (beyond the slider\'s span)' : ''}`);
    box.classList.toggle('beyond', beyond);
  };
  const flush = () => {
    scheduled = false;
    if (owed === null) return;
    if (busy(released)) {
      scheduled = true;
      requestAnimationFrame(flush);
      return;
    }
    const v = owed;
    owed = null;
    onChange(f.path, v, { push: first });
    first = false;
    if (released) {
      released = false;
      dragging = false;
      first = true;
    }
  };
  range.addEventListener('input', () => {
    dragging = true;
    const v = sliderValue(f.slider, Number(range.value), f.kind);
    input.value = String(v);
    describe(v);
    owed = v;
    if (!scheduled) {
      scheduled = true;
      requestAnimationFrame(flush);
    }
  });
  // The end of a drag (or a key's move): the next move is a new entry of the history, once
  // the last value has gone.
  range.addEventListener('change', () => {
    if (owed === null) {
      dragging = false;
      first = true;
    } else {
      released = true;
      if (!scheduled) flush();
    }
  });
  const holding = () => dragging && document.activeElement === range;
  return {
    box,
    holding,
    /** Shows `value` (from the configuration) unless a drag holds the control. */
    show(value) {
      if (holding()) return;
      if (value === null || value === undefined) range.value = String(SLIDER_STEPS);
      else range.value = String(sliderPosition(f.slider, value).position);
      describe(value);
    },
  };
}
