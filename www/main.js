// Entry point: compiles the wasm module once, starts the simulation worker with it, reads the
// lab from the URL and mounts that lab's page. Everything that simulates runs in the worker.
import 'uplot/dist/uPlot.min.css';
import './style.css';
// The modules' URLs through Vite: files next to the page, or inlined in the offline build.
// The module of every lab serves the offline file (whose list of one-lab modules is empty)
// and a build without them; the served page loads the module of the lab it shows.
import wasmUrl from './pkg/smclab_bg.wasm?url';
import labModules from './pkg/labs/index.js';
// The worker as a Blob URL in both builds, so the single offline file carries it too.
import SimWorker from './engine/worker.js?worker&inline';
import { createEngine } from './engine/client.js';
import { makeChart } from './charts.js';
import { mountLab } from './lab_page.js';
import { formatState, readState } from './url_state.js';
import { missingFeature } from './wasm_features.js';
import * as labPages from './labs.js';

/** The page of each lab, by name. */
const PAGES = Object.fromEntries(Object.values(labPages).map((p) => [p.name, p]));

function showFatal(message) {
  const el = document.getElementById('fatal');
  el.textContent = message;
  el.hidden = false;
  // Not a live region (the status line is the page's one): the focus takes the reader there.
  el.focus();
}

window.addEventListener('error', (ev) => showFatal(`The page stopped: ${ev.message}. Reload the page to start again.`));
window.addEventListener('unhandledrejection', (ev) => showFatal(`The page stopped: ${ev.reason}`));

/**
 * The module for the lab a link asks for: that lab's own, or for a link to no such lab the
 * first lab's (which the page then opens), or the module of every lab when there are none.
 */
function moduleUrl(asked) {
  return (labModules.find(([name]) => name === asked) ?? labModules[0])?.[1] ?? wasmUrl;
}

/** The lab tabs, one per lab of the registry (`labs()`: its title), the lab on the page marked. */
function drawTabs(labs, lab) {
  const nav = document.querySelector('nav.tabs');
  nav.replaceChildren(...labs.map((s) => {
    const a = document.createElement('a');
    a.href = `?lab=${s.lab}`;
    a.className = `tab${s.lab === lab ? ' active' : ''}`;
    a.dataset.lab = s.lab;
    a.textContent = s.title;
    if (s.lab === lab) a.setAttribute('aria-current', 'page');
    return a;
  }));
}

async function boot() {
  const { embed } = readState(window.location.search);
  document.body.classList.toggle('embed', embed);
  const missing = missingFeature();
  if (missing) throw new Error(missing);
  const bytes = await (await fetch(moduleUrl(readState(window.location.search).lab))).arrayBuffer();
  const module = await WebAssembly.compile(bytes);
  const engine = createEngine({ module, createWorker: () => new SimWorker({ name: 'smclab' }) });
  const { presets, schema, tuningSpecs, lessons, labs } = await engine.ready;
  // The labs are the module's; a link to no such lab opens the first.
  const { lab } = readState(window.location.search, null, schema.map((s) => s.lab));
  drawTabs(labs, lab);
  if (!PAGES[lab]) throw new Error(`the module has a lab "${lab}" for which the page has no view (www/labs.js lists the pages)`);
  // A link to another lab's lesson opens that lab.
  const wanted = readState(window.location.search).lesson;
  const lesson = wanted && lessons.find((l) => l.id === wanted.id);
  if (lesson && lesson.lab !== lab) {
    window.location.replace(`?lab=${lesson.lab}&lesson=${lesson.id}&step=${wanted.step}`);
    return;
  }
  // A lesson's link without a preset starts on its step: the step's preset and settings, or,
  // for a step with a question, its preset alone (the settings wait for the prediction). The
  // link's open panels stay.
  const params = new URLSearchParams(window.location.search);
  if (lesson && !params.has('preset')) {
    const step = lesson.steps[Math.min(wanted.step, lesson.steps.length) - 1];
    const { panels } = readState(window.location.search);
    const query = formatState({ lab, preset: step.preset, embed, present: params.get('present') === '1', panels, overrides: step.predict ? {} : step.set ?? {},
      lesson: { id: lesson.id, step: Math.min(wanted.step, lesson.steps.length) } });
    window.history.replaceState(null, '', query);
  }
  const app = document.getElementById('app');
  app.replaceChildren();
  // For tests and embedding pages: the lab's controller, the engine, and the chart maker.
  window.smclab = { controller: mountLab(app, { lab: PAGES[lab], engine, presets, schema, tuningSpecs, lessons, labs }), engine, makeChart };
}

boot().catch((e) => showFatal(`The simulator could not start: ${e.message ?? e}`));
// The charts and canvases take their colours when drawn and built; a change of the system's
// theme reloads the page, whose URL holds the whole state.
window.matchMedia?.('(prefers-color-scheme: dark)').addEventListener?.('change', () => window.location.reload());
