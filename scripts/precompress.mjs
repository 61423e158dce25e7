// After `vite build`: writes a brotli (`.br`) and a gzip (`.gz`) copy beside every file of
// dist/ worth compressing, for static hosts that serve precompressed files (and for
// scripts/serve.mjs, which prefers them), and prints what the page transfers.
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join } from 'node:path';
import { brotliCompressSync, gzipSync, constants } from 'node:zlib';
import { COMPRESSIBLE } from './serve.mjs';

const root = process.argv[2] ?? 'dist';

function* files(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* files(path);
    else if (COMPRESSIBLE.has(extname(name))) yield path;
  }
}

let raw = 0;
let br = 0;
let gz = 0;
for (const path of files(root)) {
  const body = readFileSync(path);
  const b = brotliCompressSync(body, { params: { [constants.BROTLI_PARAM_QUALITY]: 11, [constants.BROTLI_PARAM_SIZE_HINT]: body.length } });
  const g = gzipSync(body, { level: 9 });
  writeFileSync(`${path}.br`, b);
  writeFileSync(`${path}.gz`, g);
  raw += body.length;
  br += b.length;
  gz += g.length;
}
const kb = (n) => `${(n / 1000).toFixed(0)} kB`;
console.log(`precompress: ${root}: ${kb(raw)} of text and wasm, ${kb(gz)} gzipped, ${kb(br)} brotli`);
