// Export and import on the page (issue 13, part 2): the charted run's trace as CSV (the
// columns of `smclab run --csv`, numbers that parse to the same values), the configuration
// as JSON, any chart as PNG, and a configuration loaded from a file (picker or drop), which
// the worker validates like any edit. No DOM beyond the download link and the file reader.

/** The trace `buffer` (a TraceBuffer) as CSV text: a header of its column names, then one
 * line a row; every number in its shortest round-trip form. */
export function traceCsv(buffer) {
  const cols = buffer.names.map((n) => buffer.get(n));
  const lines = [buffer.names.join(',')];
  for (let i = 0; i < buffer.length; i++) lines.push(cols.map((c) => String(c[i])).join(','));
  return `${lines.join('\n')}\n`;
}

/** Offers `data` (text or a Blob) as a download called `name`. */
export function download(name, data, type = 'text/plain') {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** A file's name for the preset `preset` with extension `ext`. */
const GREEK = { α: 'alpha', β: 'beta', γ: 'gamma', δ: 'delta', ε: 'eps', ζ: 'zeta', η: 'eta', θ: 'theta', κ: 'kappa', λ: 'lambda', μ: 'mu', ν: 'nu', ξ: 'xi', π: 'pi', ρ: 'rho', σ: 'sigma', τ: 'tau', φ: 'phi', χ: 'chi', ψ: 'psi', ω: 'omega', Γ: 'Gamma', Δ: 'Delta', Θ: 'Theta', Λ: 'Lambda', Σ: 'Sigma', Φ: 'Phi', Ψ: 'Psi', Ω: 'Omega' };

/** A safe file name for `preset` (or a chart's title): Greek letters spelled out (a chart of
 * σ keeps "sigma"), anything else but letters, digits, `_` and `-` made a `-`. */
export const fileName = (preset, ext) => `smclab-${String(preset).replace(/[α-ωΑ-Ω]/g, (c) => GREEK[c] ?? '-').replace(/[^A-Za-z0-9_-]+/g, '-')}.${ext}`;

/** The deepest nesting of lists and objects the module takes, as the CLI
 * (`shell::json_in::MAX_DEPTH`). */
export const MAX_DEPTH = 64;

/** The nesting depth of the parsed JSON `value` (a scalar 0, `[]` 1, `[[1]]` 2), walked
 * without recursion and given up once past `limit`: a file of 100,000 nested `[` must not
 * reach postMessage, whose structured clone recurses until the stack overflows. */
export function jsonDepth(value, limit = Infinity) {
  let max = 0;
  const stack = [[value, 0]];
  while (stack.length) {
    const [v, d] = stack.pop();
    if (!v || typeof v !== 'object') continue;
    if (d + 1 > max) max = d + 1;
    if (max > limit) return max;
    for (const child of Object.values(v)) stack.push([child, d + 1]);
  }
  return max;
}

/** Reads `file` as JSON: `{config}` or `{error}` naming the file, its size or its depth (both
 * checked here, on the main thread, before anything is posted to a worker). */
export async function readConfigFile(file) {
  let text;
  try {
    text = await file.text();
  } catch (e) {
    return { error: `${file.name} could not be read: ${e.message ?? e}` };
  }
  if (text.length > 4_000_000) return { error: `${file.name} is over 4 MB: not a configuration` };
  try {
    const config = JSON.parse(text);
    if (!config || typeof config !== 'object' || Array.isArray(config)) return { error: `${file.name} is not a configuration object` };
    if (jsonDepth(config, MAX_DEPTH) > MAX_DEPTH) {
      return { error: `${file.name} is nested deeper than ${MAX_DEPTH} levels of lists and objects: not a configuration (the settings on screen are kept)` };
    }
    return { config };
  } catch (e) {
    // JSON.parse itself may overflow its stack on deep nesting: a RangeError, named so.
    if (e instanceof RangeError) return { error: `${file.name} is nested too deeply to read: not a configuration (the settings on screen are kept)` };
    return { error: `${file.name} is not valid JSON: ${e.message}` };
  }
}
