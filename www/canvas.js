// Sizing a hand-drawn canvas for the screen's pixel ratio.

/** Sizes `canvas` to `w` x `h` CSS pixels (height only when `keepWidth`), sharp on high-DPI
 * screens; returns its 2-D context, cleared, in CSS-pixel units. */
export function fitCanvas(canvas, w, h, keepWidth = false) {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = w * dpr;
  canvas.height = h * dpr;
  if (!keepWidth) canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  const g = canvas.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  return g;
}

/** A canvas appended to `host` with `id`, `className` and, as an image, `label` for screen
 * readers (the views describe their data in it as they draw). */
export function makeCanvas(host, id, className, label) {
  const canvas = document.createElement('canvas');
  canvas.id = id;
  canvas.className = className;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', label);
  host.append(canvas);
  return canvas;
}
