#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// scripts/serve.mjs: the playground's static server. No dependencies (node:http only).
//
// Serves these folders of the repository, nothing else:
//   /web/...      the playground pages and their UI kit
//   /wasm/js/...  the npm package's hand-written ESM layer (pages import it through an
//                 import map, "inbetween": "/wasm/js/index.js", so the playground runs
//                 exactly the package's code)
//   /dist/...     the compiled module (dist/inbetween.wasm and its glue dist/inbetween.mjs)
//   /README.md, /docs/...   (as plain text; the landing page and the figure index link to
//                 them)
//   /node_modules/three/build/...  three.js (a devDependency) for the 3D pages, imported
//                 through the import map "three": "/node_modules/three/build/three.module.js";
//                 nothing else under node_modules/ is served
// `/` and `/index.html` redirect to /web/index.html. Every response carries
// Cache-Control: no-store so that edits show up on reload, except .wasm files: those are
// application/wasm with Cache-Control: no-cache and an ETag (size + mtime), so the browser
// keeps them, revalidates each visit (304 while unchanged) and reuses its code cache, the
// compiled machine code V8 stores beside a cached .wasm.
//
// Cross-origin isolation (`isolated: true`, or ISOLATED=1 for the script): every response
// also carries Cross-Origin-Opener-Policy: same-origin, Cross-Origin-Embedder-Policy:
// require-corp and Cross-Origin-Resource-Policy: same-origin, so pages get
// crossOriginIsolated === true, SharedArrayBuffer, and load()'s threaded module
// (docs/threads.md). Off by default: a page then behaves as on an ordinary host.
//
// As a script: `PORT=8080 node scripts/serve.mjs` (PORT=0 picks a free port) prints
//   inbetween playground: http://127.0.0.1:PORT/
// and keeps serving. As a module: `startServer({ port, host, isolated }) -> { url, port, close() }`.
import { createServer } from 'node:http';
import { stat, readFile } from 'node:fs/promises';
import { resolve, join, extname, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const REPO = resolve(fileURLToPath(new URL('..', import.meta.url)));
const PREFIXES = ['web', 'wasm/js', 'dist', 'docs', 'node_modules/three/build'];
const FILES = ['README.md']; // single files the landing page links to

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
};

const ISOLATION_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
};

function send(res, status, body, headers = {}) {
  res.writeHead(status, {
    'Content-Type': 'text/plain; charset=utf-8',
    'Cache-Control': 'no-store',
    'X-Content-Type-Options': 'nosniff',
    ...headers,
  });
  res.end(body);
}

// Maps a URL path to a file inside one of the whitelisted folders, or null.
function resolvePath(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0') || decoded.includes('\\')) return null;
  const parts = decoded.split('/').filter((p) => p !== '' && p !== '.');
  if (parts.some((p) => p === '..')) return null;
  const rel = parts.join('/');
  if (FILES.includes(rel)) return { file: resolve(root, ...parts), isPrefixRoot: false };
  const prefix = PREFIXES.find((p) => rel === p || rel.startsWith(p + '/'));
  if (!prefix) return null;
  const base = resolve(root, prefix);
  const file = resolve(root, ...parts);
  if (file !== base && !file.startsWith(base + sep)) return null;
  return { file, isPrefixRoot: file === base };
}

function handler(root, isolated) {
  return async (req, res) => {
    if (isolated) for (const [name, value] of Object.entries(ISOLATION_HEADERS)) res.setHeader(name, value);
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        send(res, 405, 'method not allowed\n', { Allow: 'GET, HEAD' });
        return;
      }
      const url = new URL(req.url, 'http://localhost');
      const path = url.pathname;
      if (path === '/' || path === '/index.html') {
        send(res, 302, 'see /web/index.html\n', { Location: '/web/index.html' + url.search });
        return;
      }
      if (path === '/favicon.ico') {
        send(res, 204, '');
        return;
      }
      const target = resolvePath(root, path);
      if (!target) {
        send(res, 404, 'not found\n');
        return;
      }
      let file = target.file;
      let info;
      try {
        info = await stat(file);
      } catch {
        send(res, 404, 'not found\n');
        return;
      }
      if (info.isDirectory()) {
        if (!path.endsWith('/')) {
          send(res, 301, 'moved\n', { Location: path + '/' + url.search });
          return;
        }
        file = join(file, 'index.html');
        try {
          info = await stat(file);
        } catch {
          send(res, 404, 'not found\n');
          return;
        }
        if (!info.isFile()) {
          send(res, 404, 'not found\n');
          return;
        }
      } else if (!info.isFile()) {
        send(res, 404, 'not found\n');
        return;
      }
      const ext = extname(file).toLowerCase();
      const type = MIME[ext] || 'application/octet-stream';
      const caching = ext === '.wasm'
        ? { 'Cache-Control': 'no-cache', ETag: `"${info.size.toString(16)}-${Math.floor(info.mtimeMs).toString(16)}"` }
        : { 'Cache-Control': 'no-store' };
      if (caching.ETag && req.headers['if-none-match'] === caching.ETag) {
        res.writeHead(304, { ...caching, 'X-Content-Type-Options': 'nosniff' });
        res.end();
        return;
      }
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': type,
        'Content-Length': body.length,
        ...caching,
        'X-Content-Type-Options': 'nosniff',
      });
      res.end(req.method === 'HEAD' ? undefined : body);
    } catch (err) {
      send(res, 500, 'internal error\n');
    }
  };
}

/**
 * Starts the static server.
 * @param {{ port?: number, host?: string, root?: string, isolated?: boolean }} [options]
 *   port: default 8080, 0 picks a free port; host: default 127.0.0.1;
 *   root: the folder holding web/, wasm/js/ and dist/ (default: this repository);
 *   isolated: send the cross-origin isolation headers (default false).
 * @returns {Promise<{ url: string, port: number, close(): Promise<void> }>}
 */
export function startServer({ port = 8080, host = '127.0.0.1', root = REPO, isolated = false } = {}) {
  const server = createServer(handler(resolve(root), isolated === true));
  return new Promise((resolvePromise, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const actual = server.address().port;
      const shownHost = host.includes(':') ? `[${host}]` : host;
      resolvePromise({
        url: `http://${shownHost}:${actual}/`,
        port: actual,
        server,
        close: () =>
          new Promise((done) => {
            server.close(() => done());
            server.closeAllConnections?.();
          }),
      });
    });
  });
}

const isMain = process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  const raw = process.env.PORT;
  const port = raw === undefined || raw === '' ? 8080 : Number(raw);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve.mjs: PORT must be an integer in [0, 65535], got ${JSON.stringify(raw)}`);
    process.exit(2);
  }
  const isolated = process.env.ISOLATED === '1';
  startServer({ port, host: process.env.HOST || '127.0.0.1', isolated }).then(
    ({ url }) => console.log(`inbetween playground: ${url}${isolated ? ' (cross-origin isolated)' : ''}`),
    (err) => {
      console.error(`serve.mjs: cannot listen on port ${port}: ${err.message}`);
      process.exit(1);
    },
  );
}
