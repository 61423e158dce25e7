// Entry point: loads the wasm module, reads the URL state and mounts the chosen lab.
import 'uplot/dist/uPlot.min.css';
import './style.css';
import init, * as wasm from './pkg/smclab.js';
// The module's URL through Vite: a file next to the page, or inlined in the offline build.
import wasmUrl from './pkg/smclab_bg.wasm?url';
import { readState } from './url_state.js';
import { mountTracking } from './tracking/lab.js';
import { mountAbs } from './abs/lab.js';
import { mountVss } from './vss/lab.js';

function showFatal(message) {
  const el = document.getElementById('fatal');
  el.textContent = message;
  el.hidden = false;
}

// A panic in wasm surfaces as a RuntimeError; show it rather than leave a frozen page.
window.addEventListener('error', (ev) => showFatal(`The simulator stopped: ${ev.message}. Reload the page to start again.`));
window.addEventListener('unhandledrejection', (ev) => showFatal(`The simulator stopped: ${ev.reason}`));

async function boot() {
  const state = readState(window.location.search);
  document.body.classList.toggle('embed', state.embed);
  await init({ module_or_path: wasmUrl });
  const presets = wasm.presets();
  const app = document.getElementById('app');
  app.replaceChildren();
  for (const tab of document.querySelectorAll('.tab')) {
    tab.classList.toggle('active', tab.dataset.lab === state.lab);
  }
  if (state.lab === 'abs') mountAbs(app, { wasm, presets, state });
  else if (state.lab === 'vss') mountVss(app, { wasm, presets, state });
  else mountTracking(app, { wasm, presets, state });
}

boot();
