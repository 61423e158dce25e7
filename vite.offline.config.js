import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { katexWoff2 } from './scripts/vite-katex-woff2.mjs';

// The offline file carries the module of every lab once, not also each lab's own module
// (www/pkg/labs/index.js is read as an empty list, so the page takes the module of every lab).
const NO_LAB_MODULES = '\0smclab-no-lab-modules';
function everyLabModule() {
  return {
    name: 'smclab-every-lab-module',
    enforce: 'pre',
    resolveId(id) {
      return /(^|\/)pkg\/labs\/index\.js$/.test(id) ? NO_LAB_MODULES : null;
    },
    load(id) {
      return id === NO_LAB_MODULES ? 'export default [];' : null;
    },
  };
}

// One self-contained HTML file (scripts, styles and the wasm module inlined) for mailing or
// opening from disk: `npm run build:offline` writes dist-offline/index.html.
export default defineConfig({
  base: './',
  // From file:// (an opaque origin) Chromium does not start a module worker from a Blob URL,
  // so the offline file bundles the same worker as a classic script (measured here).
  worker: { format: 'iife' },
  // The inline script's CSP hash is added by scripts/csp-offline.mjs after the build.
  plugins: [everyLabModule(), katexWoff2(), viteSingleFile()],
  // The custom element's script and its example page belong to the served build only.
  publicDir: false,
  build: {
    outDir: 'dist-offline',
    emptyOutDir: true,
    target: 'es2022',
    reportCompressedSize: false,
    assetsInlineLimit: 100_000_000,
  },
});
