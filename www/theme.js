// The page's colours: the light or dark theme the system asks for (CSS variables of
// style.css, read when a view draws), and a colour-blind-safe palette for the series, the
// Okabe-Ito set (M. Okabe and K. Ito, "Color Universal Design", 2008), ordered so that the
// first colours keep their contrast on both grounds.

/** The series palette: Okabe-Ito's blue, vermillion, bluish green, orange, reddish purple,
 * sky blue and yellow, then grey and darker shades for a ninth to twelfth series (grey last
 * of the first eight: it vanishes on the grey road of the ABS view). */
export const PALETTE = [
  '#0072B2', '#D55E00', '#009E73', '#E69F00', '#CC79A7', '#56B4E9',
  '#F0E442', '#8a8a8a', '#004f7c', '#9a4400', '#006e51', '#a36f00',
];

/** The theme colour `name` (`fg`, `muted`, `line`, `panel`, `bg`, `accent`, `bad`). */
export function colour(name) {
  const v = globalThis.getComputedStyle?.(document.documentElement).getPropertyValue(`--${name}`).trim();
  return v || { fg: '#1b1f24', muted: '#5b6570', line: '#d8dde3', panel: '#fff', bg: '#f7f8fa', accent: '#1f5fa8', bad: '#b42318' }[name];
}

/** True when the dark theme is in use. */
export const dark = () => globalThis.matchMedia?.('(prefers-color-scheme: dark)').matches ?? false;
