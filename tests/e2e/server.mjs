/**
 * A tiny static server for the browser tests and the app benchmark. It serves dist/ at `/` and at
 * the sub-path `/course/quaternions/` (dist/ must work from any sub-path), gzips text responses the
 * way a static host would, and serves `/course/host.html`, a course page that embeds a lesson in
 * an iframe: `/course/host.html?src=<iframe src>&width=<px>[&height=<px>][&script=<resize script src>]`.
 * An absolute `src` on `localhost` puts the lesson on another origin than the host page's
 * 127.0.0.1, as on a real course site.
 *
 * Usage: node tests/e2e/server.mjs [port] [distDir]   (default 4173, ./dist)
 */
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.json': 'application/json; charset=utf-8',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.webp': 'image/webp',
  '.woff2': 'font/woff2',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};
const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.svg', '.json', '.txt']);
export const SUBPATH = '/course/quaternions/';

const attr = (s) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
const hostPage = (src, width, height, script) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>Course page embedding a lesson</title><link rel="icon" href="data:,">
<style>body{font-family:system-ui,sans-serif;margin:0;padding:16px}iframe{display:block}</style></head>
<body><main><h1>Week 3: rotations</h1><p>The lesson below is embedded from Quaternion Lab.</p>
<iframe id="lesson" src="${attr(src)}" title="Quaternion Lab lesson" width="${width}" height="${height}" style="border:0;max-width:100%"></iframe>
<p id="after">Text after the lesson.</p>
${script ? `<script src="${attr(script)}" async></script>` : ''}
</main></body></html>`;

export function startServer({ port = 4173, dist = resolve('dist'), host = '127.0.0.1' } = {}) {
  const root = resolve(dist);
  const server = createServer(async (req, res) => {
    try {
      const url = new URL(req.url ?? '/', 'http://localhost');
      let path = decodeURIComponent(url.pathname);
      if (path === '/course/host.html') {
        const src = url.searchParams.get('src') ?? `${SUBPATH}?embed=1#/slerp`;
        const width = Number(url.searchParams.get('width') ?? '320') || 320;
        const height = Number(url.searchParams.get('height') ?? '640') || 640;
        const script = url.searchParams.get('script');
        return send(req, res, 200, '.html', Buffer.from(hostPage(src, width, height, script)));
      }
      if (path === '/course/quaternions') {
        res.writeHead(301, { Location: SUBPATH });
        return res.end();
      }
      if (path.startsWith(SUBPATH)) path = `/${path.slice(SUBPATH.length)}`;
      if (path.endsWith('/')) path += 'index.html';
      const file = normalize(join(root, path));
      if (!file.startsWith(root)) return send(req, res, 403, '.txt', Buffer.from('Forbidden'));
      const info = await stat(file).catch(() => null);
      if (!info || !info.isFile())
        return send(req, res, 404, '.txt', Buffer.from(`Not found: ${url.pathname}`));
      return send(req, res, 200, extname(file), await readFile(file));
    } catch (error) {
      return send(req, res, 500, '.txt', Buffer.from(String(error)));
    }
  });
  return new Promise((resolvePromise, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => resolvePromise(server));
  });
}

function send(req, res, status, ext, body) {
  // As a static host serves a Vite build: the hashed files under assets/ never change, so the
  // page and its render worker share one download of each; anything else is asked for afresh.
  const hashed = status === 200 && req.url?.startsWith(`${SUBPATH}assets/`);
  const headers = {
    'Content-Type': TYPES[ext] ?? 'application/octet-stream',
    'Cache-Control': hashed ? 'public, max-age=31536000, immutable' : 'no-store',
  };
  const gzip =
    COMPRESSIBLE.has(ext) && /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''));
  const payload = gzip ? gzipSync(body, { level: 9 }) : body;
  if (gzip) headers['Content-Encoding'] = 'gzip';
  headers['Content-Length'] = String(payload.length);
  res.writeHead(status, headers);
  res.end(req.method === 'HEAD' ? undefined : payload);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const port = Number(process.argv[2] ?? process.env.PORT ?? 4173);
  const dist = process.argv[3] ?? 'dist';
  startServer({ port, dist }).then(() => {
    console.log(
      `Serving ${dist} at http://127.0.0.1:${port}/ and http://127.0.0.1:${port}${SUBPATH}`,
    );
  });
}
