import { defineConfig } from 'vite';
import { katexWoff2 } from './scripts/vite-katex-woff2.mjs';

// Relative asset URLs (`base: './'`) so dist/ works under any sub-path of any static server.
export default defineConfig({
  base: './',
  plugins: [katexWoff2()],
  // The simulation worker is a module worker (ES imports), inlined as a Blob URL.
  worker: { format: 'es' },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    reportCompressedSize: false,
  },
  server: { port: 5173, strictPort: false },
});
