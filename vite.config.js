import { defineConfig } from 'vite';

// Relative asset URLs (`base: './'`) so dist/ works under any sub-path of any static server.
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    reportCompressedSize: false,
  },
  server: { port: 5173, strictPort: false },
});
