// The theory panel: the lab's governing equations typeset by KaTeX (bundled, so it works
// offline), each with the report's equation number and a line on what its terms do. A symbol
// tied to a parameter (\F{symbol}{path} in the equations) lights up its field when hovered or
// focused, and the field lights up its symbols; clicking a symbol goes to the field.
import { el } from '../form.js';

/** KaTeX options: \F{symbol}{path} becomes a span with data-field="path" (\htmlData is
 * trusted for that alone). */
export const KATEX_OPTIONS = {
  displayMode: true,
  throwOnError: false,
  strict: 'ignore',
  trust: (ctx) => ctx.command === '\\htmlData',
  macros: { '\\F': '\\htmlData{field=#2}{#1}' },
};

/** The paths the equations of `content` tie symbols to. */
export function fieldPaths(content) {
  return [...new Set(content.equations.flatMap((e) => [...e.tex.matchAll(/\\F\{(?:[^{}]|\{[^{}]*\})*\}\{([^}]+)\}/g)].map((m) => m[1])))];
}

/** An equation's TeX as a screen reader's label: the field ties and the tag dropped. */
export function readableTex(tex) {
  return tex.replace(/\\F\{((?:[^{}]|\{[^{}]*\})*)\}\{[^}]+\}/g, '$1').replace(/\\tag\{[^}]*\}/g, '').replace(/\s+/g, ' ').trim();
}

/** The equation's TeX with its number as a tag (`25), (27` shows "(25), (27)"). */
const withTag = (e) => (e.tag ? `${e.tex} \\tag{${e.tag.replaceAll('–', '--')}}` : e.tex);

/** Mounts the panel of `content` (the lab's theory: `{intro, equations}`, from its folder) in
 * `host` (closed unless `open`); `panelHost` holds the parameter fields, `onToggle(open)` is
 * told when it opens or closes. */
export function mountTheoryPanel(host, { content, panelHost, sideBox, open = false, onToggle }) {
  if (!content) return null;
  const body = el('div', { className: 'theory-body' });
  const box = el('details', { className: 'theory-box', id: 'theory', open }, el('summary', { textContent: 'Theory: the equations' }), body);
  host.append(box);
  let drawn = false;

  async function draw() {
    if (drawn) return;
    drawn = true;
    body.replaceChildren(el('p', { className: 'theory-intro', textContent: 'Typesetting…' }));
    const [{ default: katex }] = await Promise.all([import('katex'), import('katex/dist/katex.min.css')]);
    const items = content.equations.map((e) => {
      const math = el('div', { className: 'theory-math' });
      katex.render(withTag(e), math, KATEX_OPTIONS);
      return el('section', { className: 'theory-eq' }, el('h3', { textContent: e.title }), math, el('p', { textContent: e.text }));
    });
    const hint = el('p', { className: 'theory-hint', textContent: 'Hover a highlighted symbol to find its field in the parameter panel (click to go there); hover a field to find its symbols.' });
    body.replaceChildren(el('p', { className: 'theory-intro', textContent: content.intro }), hint, ...items);
    // The rendering is what a screen reader meets (a group named by the equation's TeX, its
    // text read as drawn), not KaTeX's MathML copy, which is hidden instead: so the tied
    // symbols within it are neither hidden nor read twice, and each is a link to its field
    // with a focus ring. A wide equation scrolls, by keyboard too.
    for (const m of body.querySelectorAll('.katex')) {
      const html = m.querySelector('.katex-html');
      const mathml = m.querySelector('.katex-mathml');
      const tex = m.querySelector('annotation')?.textContent ?? '';
      if (!html) continue;
      html.removeAttribute('aria-hidden');
      html.setAttribute('role', 'group');
      html.setAttribute('aria-label', `equation: ${readableTex(tex)}`);
      mathml?.setAttribute('aria-hidden', 'true');
    }
    for (const box of body.querySelectorAll('.theory-math')) {
      box.tabIndex = 0;
      box.setAttribute('aria-label', 'equation (scrolls sideways when wide)');
    }
    for (const s of body.querySelectorAll('[data-field]')) {
      s.tabIndex = 0;
      s.setAttribute('role', 'link');
      s.setAttribute('aria-label', `${s.textContent}: the field ${s.dataset.field}`);
    }
    box.dataset.ready = '1';
  }

  const fieldOf = (path) => panelHost.querySelector(`.field[data-path="${CSS.escape(path)}"]`);
  const symbolsOf = (path) => body.querySelectorAll(`[data-field="${CSS.escape(path)}"]`);
  const light = (path, on) => {
    fieldOf(path)?.classList.toggle('linked', on);
    for (const s of symbolsOf(path)) s.classList.toggle('linked', on);
  };
  const symbolAt = (ev) => ev.target.closest?.('[data-field]');
  for (const [type, on] of [['mouseover', true], ['mouseout', false], ['focusin', true], ['focusout', false]]) {
    body.addEventListener(type, (ev) => { const s = symbolAt(ev); if (s) light(s.dataset.field, on); });
    panelHost.addEventListener(type, (ev) => { const f = ev.target.closest?.('.field[data-path]'); if (f) light(f.dataset.path, on); });
  }
  const go = (s) => {
    const f = fieldOf(s.dataset.field);
    if (!f) return;
    if (sideBox) sideBox.open = true;
    f.scrollIntoView({ block: 'nearest' });
    f.querySelector('input, select, textarea')?.focus();
  };
  body.addEventListener('click', (ev) => { const s = symbolAt(ev); if (s) go(s); });
  body.addEventListener('keydown', (ev) => { const s = symbolAt(ev); if (s && (ev.key === 'Enter' || ev.key === ' ')) { ev.preventDefault(); go(s); } });
  box.addEventListener('toggle', () => {
    if (box.open) draw();
    onToggle?.(box.open);
  });
  if (open) draw();
  return { box };
}
