// A small static file server for dist/ (or any folder), used by `npm start` and by the
// browser tests, which start it inside the test process. It sends compressed responses
// (brotli or gzip as the browser accepts: a precompressed `.br` / `.gz` beside the file, as
// `npm run build` writes them, or compressed once and kept in memory) and cache headers: the
// content-hashed files of `assets/` are immutable for a year, everything else (index.html,
// the embed script) is revalidated by its ETag, answered 304 when unchanged.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { createHash } from 'node:crypto';
import { brotliCompressSync, gzipSync, constants } from 'node:zlib';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
};

/** The types worth compressing (fonts and images are compressed already). */
export const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.wasm', '.json', '.svg']);

/** `cache-control` for a path under the root: hashed build assets for a year, the rest
 * revalidated. */
export function cacheControl(path) {
  return /(^|\/)assets\//.test(path) ? 'public, max-age=31536000, immutable' : 'no-cache';
}

/** The encoding to send for an `accept-encoding` header: `br`, `gzip` or null. */
export function pickEncoding(accept = '') {
  const offered = new Map(String(accept).split(',').map((part) => {
    const [name, ...params] = part.trim().toLowerCase().split(';');
    const q = params.map((p) => p.trim()).find((p) => p.startsWith('q='));
    return [name, q ? Number(q.slice(2)) : 1];
  }));
  for (const enc of ['br', 'gzip']) if ((offered.get(enc) ?? offered.get('*') ?? 0) > 0) return enc;
  return null;
}

/** Serves `root` on 127.0.0.1:`port` (0 picks a free port); resolves to `{server, url}`. */
export function serve(root, port = 0, prefix = '/') {
  const base = resolve(root);
  const memo = new Map(); // `${file}|${mtime}|${encoding}` -> compressed body, `${file}|${mtime}` -> ETag
  const server = createServer(async (req, res) => {
    try {
      let path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      if (!path.startsWith(prefix)) throw new Error('outside prefix');
      path = normalize('/' + path.slice(prefix.length));
      let file = join(base, path);
      if (file !== base && !file.startsWith(base + sep)) throw new Error('outside root');
      let info = await stat(file);
      if (info.isDirectory()) {
        file = join(file, 'index.html');
        info = await stat(file);
      }
      const ext = extname(file);
      const body = await readFile(file);
      const version = `${file}|${info.mtimeMs}`;
      if (!memo.has(version)) memo.set(version, `"${createHash('sha256').update(body).digest('base64url').slice(0, 22)}"`);
      const etag = memo.get(version);
      const headers = {
        'content-type': TYPES[ext] ?? 'application/octet-stream',
        'cache-control': cacheControl(file.slice(base.length).replaceAll(sep, '/')),
        etag,
        vary: 'accept-encoding',
      };
      if (req.headers['if-none-match'] === etag) {
        res.writeHead(304, headers);
        res.end();
        return;
      }
      let out = body;
      const encoding = COMPRESSIBLE.has(ext) ? pickEncoding(req.headers['accept-encoding']) : null;
      if (encoding) {
        const key = `${version}|${encoding}`;
        out = memo.get(key);
        if (!out) {
          const sibling = `${file}.${encoding === 'br' ? 'br' : 'gz'}`;
          out = await readFile(sibling).catch(() => null)
            ?? (encoding === 'br' ? brotliCompressSync(body, { params: { [constants.BROTLI_PARAM_QUALITY]: 9 } }) : gzipSync(body, { level: 9 }));
          memo.set(key, out);
        }
        headers['content-encoding'] = encoding;
      }
      headers['content-length'] = String(out.length);
      res.writeHead(200, headers);
      res.end(req.method === 'HEAD' ? undefined : out);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain' });
      res.end('not found');
    }
  });
  return new Promise((ok) => {
    server.listen(port, '127.0.0.1', () => {
      ok({ server, url: `http://127.0.0.1:${server.address().port}${prefix}` });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = process.argv[2] ?? 'dist';
  const port = Number(process.env.PORT ?? 8080);
  const { url } = await serve(root, port);
  console.log(`SMC Lab is served at ${url}  (Ctrl+C stops it)`);
}
