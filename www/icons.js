// Inline SVG icons for the toolbar, so that no icon depends on the fonts installed (a glyph
// such as ▶ or ⟲ comes from whatever font has it, or from none). Each is a 16 x 16 path in
// the button's text colour, hidden from screen readers (the button's word says it).

const PATHS = {
  play: 'M4 2.5v11l9-5.5z',
  pause: 'M4 2.5h3v11H4zM9 2.5h3v11H9z',
  reset: 'M8 2.5a5.5 5.5 0 1 0 5.2 3.7l-1.6.6A3.8 3.8 0 1 1 8 4.2V6.5l3.5-3-3.5-3z',
};

/** The icon `name` as an SVG element. */
export function icon(name) {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '14');
  svg.setAttribute('height', '14');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('class', 'icon');
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', PATHS[name]);
  path.setAttribute('fill', 'currentColor');
  svg.append(path);
  return svg;
}

/** Sets `button` to the icon `name` and the word `label`. */
export function setIconLabel(button, name, label) {
  if (button.dataset.icon === name && button.dataset.label === label) return;
  button.dataset.icon = name;
  button.dataset.label = label;
  button.replaceChildren(icon(name), document.createTextNode(` ${label}`));
}
