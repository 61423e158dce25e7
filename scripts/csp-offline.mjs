// After `vite build --config vite.offline.config.js`: the single file has its module script
// inlined, so its Content-Security-Policy allows that script by its SHA-256 hash (never
// 'unsafe-inline' or 'unsafe-eval'), the wasm module as the inlined data URL it is fetched
// from, and the worker as the Blob URL it is started from.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';

const file = process.argv[2] ?? 'dist-offline/index.html';
let html = readFileSync(file, 'utf8');
const hashes = [...html.matchAll(/<script type="module"[^>]*>([\s\S]*?)<\/script>/g)]
  .map((m) => `'sha256-${createHash('sha256').update(m[1], 'utf8').digest('base64')}'`);
if (!hashes.length) throw new Error(`${file}: no inline module script found`);
const policy = [
  "default-src 'none'",
  `script-src ${hashes.join(' ')} 'wasm-unsafe-eval'`,
  'worker-src blob:',
  'connect-src data:',
  "style-src 'unsafe-inline'",
  'img-src data: blob:',
  'font-src data:',
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
const meta = /<meta http-equiv="Content-Security-Policy" content="[^"]*"\s*\/?>/;
if (!meta.test(html)) throw new Error(`${file}: no Content-Security-Policy meta tag`);
html = html.replace(meta, `<meta http-equiv="Content-Security-Policy" content="${policy}" />`);
writeFileSync(file, html);
console.log(`csp-offline: ${file} allows ${hashes.length} inline script(s) by hash`);
