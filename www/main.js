// Entry point: compiles the wasm module once, starts the simulation worker with it, reads the
// lab from the URL and mounts that lab's page. Everything that simulates runs in the worker.
import 'uplot/dist/uPlot.min.css';
import './style.css';
// The module's URL through Vite: a file next to the page, or inlined in the offline build.
import wasmUrl from './pkg/smclab_bg.wasm?url';
// The worker as a Blob URL in both builds, so the single offline file carries it too.
import SimWorker from './engine/worker.js?worker&inline';
import { createEngine } from './engine/client.js';
import { makeChart } from './charts.js';
import { mountLab } from './lab_page.js';
import { formatState, readState } from './url_state.js';
import { trackingLab } from './tracking/lab.js';
import { absLab } from './abs/lab.js';
import { vssLab } from './vss/lab.js';

const LABS = { tracking: trackingLab, abs: absLab, vss: vssLab };

function showFatal(message) {
  const el = document.getElementById('fatal');
  el.textContent = message;
  el.hidden = false;
}

window.addEventListener('error', (ev) => showFatal(`The page stopped: ${ev.message}. Reload the page to start again.`));
window.addEventListener('unhandledrejection', (ev) => showFatal(`The page stopped: ${ev.reason}`));

async function boot() {
  const { lab, embed } = readState(window.location.search);
  document.body.classList.toggle('embed', embed);
  for (const tab of document.querySelectorAll('.tab')) tab.classList.toggle('active', tab.dataset.lab === lab);
  const bytes = await (await fetch(wasmUrl)).arrayBuffer();
  const module = await WebAssembly.compile(bytes);
  const engine = createEngine({ module, createWorker: () => new SimWorker({ name: 'smclab' }) });
  const { presets, schema, tuningSpecs, lessons } = await engine.ready;
  // A link to another lab's lesson opens that lab.
  const wanted = readState(window.location.search).lesson;
  const lesson = wanted && lessons.find((l) => l.id === wanted.id);
  if (lesson && lesson.lab !== lab) {
    window.location.replace(`?lab=${lesson.lab}&lesson=${lesson.id}&step=${wanted.step}`);
    return;
  }
  // A lesson's link without a preset starts on its step: the step's preset and settings.
  const params = new URLSearchParams(window.location.search);
  if (lesson && !params.has('preset')) {
    const step = lesson.steps[Math.min(wanted.step, lesson.steps.length) - 1];
    const query = formatState({ lab, preset: step.preset, embed, present: params.get('present') === '1', overrides: step.set ?? {},
      lesson: { id: lesson.id, step: Math.min(wanted.step, lesson.steps.length) } });
    window.history.replaceState(null, '', query);
  }
  const app = document.getElementById('app');
  app.replaceChildren();
  // For tests and embedding pages: the lab's controller, the engine, and the chart maker.
  window.smclab = { controller: mountLab(app, { lab: LABS[lab], engine, presets, schema, tuningSpecs, lessons }), engine, makeChart };
}

boot().catch((e) => showFatal(`The simulator could not start: ${e.message ?? e}`));
// The charts and canvases take their colours when drawn and built; a change of the system's
// theme reloads the page, whose URL holds the whole state.
window.matchMedia?.('(prefers-color-scheme: dark)').addEventListener?.('change', () => window.location.reload());
