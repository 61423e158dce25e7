// How the page writes numbers: one formatter for the summary tables, the lessons, the Tune
// panel and the status lines, so a value reads the same wherever it appears.

/** A number for the summary tables: integers as they are, others to `digits` figures, very
 * large or small ones in exponent form; a missing value (null, NaN: a metric not reached) as
 * a dash; a vector or matrix entry by entry. */
export function fmt(v, digits = 4) {
  if (v === null || v === undefined || Number.isNaN(v)) return '—';
  // A vector (several inputs' σ) or a matrix, entry by entry.
  if (Array.isArray(v)) return `[${v.map((x) => fmt(x, digits)).join(', ')}]`;
  if (typeof v !== 'number') return String(v);
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞';
  if (Number.isInteger(v)) return String(v);
  return Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(3) : v.toPrecision(digits);
}
