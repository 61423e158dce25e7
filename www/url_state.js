// The page state in the URL: `lab`, `preset`, `embed` and one `path=value` per changed
// parameter, so a copied link reopens the same run.

const RESERVED = new Set(['lab', 'preset', 'embed', 'lanes']);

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

/** Reads `{lab, preset, embed, overrides, lanes}` from a query string (`lanes`: the ABS lab's
 * comparison lanes, or null). */
export function readState(search) {
  const params = new URLSearchParams(search);
  const overrides = {};
  for (const [key, value] of params) {
    if (!RESERVED.has(key)) overrides[key] = parseValue(value);
  }
  return {
    lab: params.get('lab') ?? 'tracking',
    preset: params.get('preset'),
    embed: params.get('embed') === '1',
    overrides,
    lanes: params.has('lanes') ? params.get('lanes').split(',').filter(Boolean) : null,
  };
}

/** The query string (with its leading `?`) for a state. */
export function formatState({ lab, preset, embed, overrides, lanes }) {
  const params = new URLSearchParams();
  params.set('lab', lab);
  if (preset) params.set('preset', preset);
  if (embed) params.set('embed', '1');
  if (lanes) params.set('lanes', lanes);
  for (const [key, value] of Object.entries(overrides)) params.set(key, encodeValue(value));
  return `?${params.toString()}`;
}
