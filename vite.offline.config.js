import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { katexWoff2 } from './scripts/vite-katex-woff2.mjs';

// One self-contained HTML file (scripts, styles and the wasm module inlined) for mailing or
// opening from disk: `npm run build:offline` writes dist-offline/index.html.
export default defineConfig({
  base: './',
  // From file:// (an opaque origin) Chromium does not start a module worker from a Blob URL,
  // so the offline file bundles the same worker as a classic script (measured here).
  worker: { format: 'iife' },
  // The inline script's CSP hash is added by scripts/csp-offline.mjs after the build.
  plugins: [katexWoff2(), viteSingleFile()],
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
