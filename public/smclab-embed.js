// <smclab-lab>: a lab of SMC Lab in any page, for course material. Load this script from the
// folder that serves SMC Lab, then place the element:
//
//   <script type="module" src="https://…/smclab/smclab-embed.js"></script>
//   <smclab-lab preset="abs-dry-smc" height="720"></smclab-lab>
//
// Attributes: `preset` (a preset name), `lab` (tracking, abs, vss or vehicle; found from the
// preset when absent), `settings` (link settings such as "controller.mu=100&speed=10"), `height`
// (px, default 720). The lab runs in an iframe of the page in embed mode, so the course
// page's styles and scripts and the lab's never meet; a change of attribute reloads it.

const PAGE = new URL('./index.html', import.meta.url);

/** The lab of preset `name` (its name says it). */
function labOf(name) {
  if (!name) return 'tracking';
  if (name.startsWith('vss-')) return 'vss';
  if (name.startsWith('vehicle-')) return 'vehicle';
  if (name.startsWith('abs-') || name.startsWith('dry-to-ice') || name.startsWith('mathworks')) return 'abs';
  return 'tracking';
}

class SmclabLab extends HTMLElement {
  static observedAttributes = ['lab', 'preset', 'settings', 'height'];

  connectedCallback() {
    this.render();
  }

  attributeChangedCallback() {
    if (this.isConnected) this.render();
  }

  /** The page's URL for the element's attributes. */
  src() {
    const preset = this.getAttribute('preset');
    const url = new URL(PAGE);
    const extra = new URLSearchParams(this.getAttribute('settings') ?? '');
    url.searchParams.set('lab', this.getAttribute('lab') ?? labOf(preset));
    if (preset) url.searchParams.set('preset', preset);
    url.searchParams.set('embed', '1');
    for (const [k, v] of extra) url.searchParams.set(k, v);
    return url.href;
  }

  render() {
    const height = Math.max(200, Number(this.getAttribute('height')) || 720);
    let frame = this.querySelector('iframe');
    if (!frame) {
      frame = document.createElement('iframe');
      frame.style.cssText = 'width: 100%; border: 1px solid #d8dde3; border-radius: 6px; display: block;';
      frame.setAttribute('allow', 'fullscreen; clipboard-write');
      frame.setAttribute('loading', 'lazy');
      this.append(frame);
    }
    frame.title = `SMC Lab: ${this.getAttribute('preset') ?? 'lab'}`;
    frame.style.height = `${height}px`;
    const src = this.src();
    if (frame.src !== src) frame.src = src;
  }
}

if (!customElements.get('smclab-lab')) customElements.define('smclab-lab', SmclabLab);
