// The page's server (issue 14, part 2): compressed responses (the precompressed brotli or
// gzip copy `npm run build` writes, else compressed on the fly), cache headers (hashed assets
// immutable, the page revalidated by its ETag, 304 when unchanged), and the precompressed
// files beside every asset of the build.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { existsSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { brotliDecompressSync, gunzipSync } from 'node:zlib';
import { serve, pickEncoding, cacheControl } from '../../scripts/serve.mjs';

const built = existsSync('dist/index.html');
let server;
let url;
before(async () => { if (built) ({ server, url } = await serve('dist', 0)); });
after(async () => { if (server) await new Promise((ok) => server.close(ok)); });

/** GET `path` with `headers`; resolves to {status, headers, body (raw bytes)}. */
const get = (base, path, headers = {}) => new Promise((ok, fail) => {
  const req = request(new URL(path, base), { headers }, (res) => {
    const chunks = [];
    res.on('data', (c) => chunks.push(c));
    res.on('end', () => ok({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
  });
  req.on('error', fail);
  req.end();
});

test('the encoding follows accept-encoding, brotli first, with q-values', () => {
  assert.equal(pickEncoding('gzip, deflate, br'), 'br');
  assert.equal(pickEncoding('gzip'), 'gzip');
  assert.equal(pickEncoding('br;q=0, gzip;q=0.5'), 'gzip');
  assert.equal(pickEncoding('identity'), null);
  assert.equal(pickEncoding(''), null);
  assert.equal(pickEncoding('*'), 'br');
  assert.equal(cacheControl('/assets/index-abc.js'), 'public, max-age=31536000, immutable');
  assert.equal(cacheControl('/index.html'), 'no-cache');
});

test('the build serves its wasm and scripts compressed and cached', { skip: !built && 'run npm run build first' }, async () => {
  const assets = readdirSync('dist/assets');
  const wasm = assets.find((f) => f.endsWith('.wasm'));
  const raw = readFileSync(join('dist/assets', wasm));
  const br = await get(url, `assets/${wasm}`, { 'accept-encoding': 'gzip, br' });
  assert.equal(br.status, 200);
  assert.equal(br.headers['content-encoding'], 'br');
  assert.equal(br.headers['content-type'], 'application/wasm');
  assert.equal(br.headers['cache-control'], 'public, max-age=31536000, immutable');
  assert.equal(br.headers.vary, 'accept-encoding');
  assert.ok(brotliDecompressSync(br.body).equals(raw), 'brotli decodes to the module');
  assert.ok(br.body.length < raw.length / 2, `${br.body.length} of ${raw.length} bytes`);
  const gz = await get(url, `assets/${wasm}`, { 'accept-encoding': 'gzip' });
  assert.equal(gz.headers['content-encoding'], 'gzip');
  assert.ok(gunzipSync(gz.body).equals(raw));
  const plain = await get(url, `assets/${wasm}`);
  assert.equal(plain.headers['content-encoding'], undefined);
  assert.ok(plain.body.equals(raw));
  // Every compressible file of the build has its precompressed copies.
  for (const f of assets.filter((a) => /\.(js|css|wasm)$/.test(a))) {
    assert.ok(assets.includes(`${f}.br`) && assets.includes(`${f}.gz`), `${f} precompressed`);
  }
  // The page itself is revalidated: its ETag answers 304.
  const page = await get(url, '', { 'accept-encoding': 'br' });
  assert.equal(page.headers['cache-control'], 'no-cache');
  assert.ok(page.headers.etag);
  const again = await get(url, '', { 'if-none-match': page.headers.etag });
  assert.equal(again.status, 304);
  assert.equal(again.body.length, 0);
  // Fonts are sent as they are.
  const font = assets.find((f) => f.endsWith('.woff2'));
  const f = await get(url, `assets/${font}`, { 'accept-encoding': 'br' });
  assert.equal(f.headers['content-encoding'], undefined);
  assert.equal(f.headers['content-type'], 'font/woff2');
});

test('a folder without precompressed files is compressed on the fly; paths outside the root are refused', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'smclab-serve-'));
  writeFileSync(join(dir, 'index.html'), '<!doctype html><title>x</title>'.repeat(50));
  writeFileSync(join(dir, 'secret.txt'), 'no');
  const { server: s, url: u } = await serve(join(dir), 0, '/lab/');
  try {
    const r = await get(u, '', { 'accept-encoding': 'br' });
    assert.equal(r.headers['content-encoding'], 'br');
    assert.match(brotliDecompressSync(r.body).toString(), /^<!doctype html>/);
    assert.equal((await get(u, '../secret.txt')).status, 404);
    assert.equal((await get(u.replace('/lab/', '/'), 'index.html')).status, 404);
    assert.equal((await get(u, '%2e%2e/%2e%2e/etc/passwd')).status, 404);
  } finally {
    await new Promise((ok) => s.close(ok));
  }
});
