// The page state in the URL: `lab`, `preset`, `embed`, `lanes`, `speed` and one `path=value` per
// changed parameter, so a copied link reopens the same run. A link is data from anywhere:
// only paths the lab's schema knows are applied, prototype keys are refused anywhere in a
// path, and keys, values and their number are capped.

import { FORBIDDEN_KEYS } from './config_edit.js';

const RESERVED = new Set(['lab', 'preset', 'embed', 'lanes', 'speed', 'present', 'panel', 'tune', 'lesson', 'step', 'theory', 'more', 'lessonfile']);

/** Longest value a link may carry for one field, characters. */
export const MAX_VALUE_CHARS = 4000;
/** Longest key, characters. */
export const MAX_KEY_CHARS = 120;
/** Most field settings one link may carry. */
export const MAX_PARAMS = 200;

/** Parses a query value: JSON when it parses (numbers, lists, null), else the plain string. */
export function parseValue(text) {
  try {
    return JSON.parse(text);
  } catch {
    return text;
  }
}

/** Encodes a value for the query: strings as they are, everything else as JSON. */
export function encodeValue(value) {
  return typeof value === 'string' ? value : JSON.stringify(value);
}

/** True when `path` is a field of `fields` (the schema's), or lies inside one of its JSON
 * fields (`road.1.surface` inside `road`); never when a key reaches a prototype. */
export function knownPath(path, fields) {
  const keys = path.split('.');
  if (keys.some((k) => k === '' || FORBIDDEN_KEYS.has(k))) return false;
  return fields.some((f) => f.path === path || (f.kind === 'json' && path.startsWith(`${f.path}.`)));
}

/** Reads `{lab, preset, embed, present, panels, overrides, lanes, speed, lesson, refused}` from a
 * query string (`panels`: `{params, tune, theory, more}`, the open state of the parameter
 * panel, the Tune panel, the theory panel and the panel's folded settings). With
 * `fields` (the schema's fields of the lab on the page), paths it does not know are left
 * out and listed in `refused`. With `labs` (the module's lab names, the first the default), a
 * lab it does not name opens the first; without, `lab` is the link's when it is shaped as a
 * name, else null. */
export function readState(search, fields = null, labs = null) {
  const params = new URLSearchParams(search);
  const asked = params.get('lab');
  const named = asked && /^[a-z][a-z0-9_]{0,31}$/.test(asked) ? asked : null;
  const lab = labs ? (labs.includes(named) ? named : labs[0]) : named;
  const overrides = {};
  const refused = [];
  let count = 0;
  for (const [key, value] of params) {
    if (RESERVED.has(key)) continue;
    const shown = key.slice(0, 40);
    if (key.length > MAX_KEY_CHARS || value.length > MAX_VALUE_CHARS || ++count > MAX_PARAMS) {
      refused.push(`${shown} (too long or too many)`);
    } else if (fields ? !knownPath(key, fields) : key.split('.').some((k) => FORBIDDEN_KEYS.has(k))) {
      refused.push(shown);
    } else {
      overrides[key] = parseValue(value);
    }
  }
  const preset = params.get('preset');
  const lanes = params.get('lanes');
  const speed = Number(params.get('speed'));
  const lesson = params.get('lesson');
  const step = Number(params.get('step') ?? 1);
  return {
    lab,
    preset: preset && preset.length <= 80 ? preset : null,
    embed: params.get('embed') === '1',
    present: params.get('present') === '1',
    panels: { params: params.get('panel') !== '0', tune: params.get('tune') === '1', theory: params.get('theory') === '1', more: params.get('more') === '1' },
    overrides,
    lanes: lanes !== null && lanes.length <= 400 ? lanes.split(',').filter(Boolean) : null,
    speed: Number.isFinite(speed) && speed > 0 ? speed : null,
    // The open lesson and its step (counted from 1), as the lesson picker set them.
    // `lessonfile=1`: the lesson was loaded from a file, which a link cannot carry.
    lesson: lesson && /^[a-z0-9-]{1,60}$/.test(lesson) ? { id: lesson, step: Number.isInteger(step) && step >= 1 && step <= 99 ? step : 1, ...(params.get('lessonfile') === '1' ? { file: true } : {}) } : null,
    refused,
  };
}

/** The query string (with its leading `?`) for a state. */
export function formatState({ lab, preset, embed, present = false, panels = null, overrides, lanes, speed = 1, lesson = null }) {
  const params = new URLSearchParams();
  params.set('lab', lab);
  if (lesson) {
    params.set('lesson', lesson.id);
    params.set('step', String(lesson.step));
    if (lesson.file) params.set('lessonfile', '1');
  }
  if (preset) params.set('preset', preset);
  if (embed) params.set('embed', '1');
  if (present) params.set('present', '1');
  if (panels && !panels.params) params.set('panel', '0');
  if (panels?.tune) params.set('tune', '1');
  if (panels?.theory) params.set('theory', '1');
  if (panels?.more) params.set('more', '1');
  if (lanes) params.set('lanes', lanes);
  if (speed !== 1) params.set('speed', String(speed));
  for (const [key, value] of Object.entries(overrides)) params.set(key, encodeValue(value));
  return `?${params.toString()}`;
}
