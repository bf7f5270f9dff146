#!/usr/bin/env node
// A small static server for trying the Skyscape web build locally, bound to 127.0.0.1 only.
//
//   node web/serve.mjs [--dir DIR] [--port 8080] [--no-isolation]
//
// By default it sends the cross-origin isolation headers (COOP + COEP) that a threaded build
// needs; --no-isolation leaves them out, as a plain static host would.
// As a module: const { url, close } = await startServer({ dir, port: 0, isolation: true });
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HOST = '127.0.0.1';
const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const DEFAULT_DIR = path.join(REPO_ROOT, 'build', 'web', 'dist');

const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.data': 'application/octet-stream',
};

function headersFor(isolation, extra) {
  const headers = { 'Cache-Control': 'no-cache', 'X-Content-Type-Options': 'nosniff', ...extra };
  if (isolation) {
    headers['Cross-Origin-Opener-Policy'] = 'same-origin';
    headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
    headers['Cross-Origin-Resource-Policy'] = 'same-origin';
  }
  return headers;
}

/* The file a URL path names inside root, or null if the path would leave root. */
function resolveInside(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const file = path.resolve(root, '.' + path.posix.normalize('/' + decoded));
  // Encoded separators ("..%2F") are decoded only after URL normalization, so check again here.
  if (file !== root && !file.startsWith(root + path.sep)) return null;
  if (decoded.split(/[\\/]/).includes('..')) return null;
  return file;
}

function handler(root, isolation, log) {
  return (req, res) => {
    const send = (status, text, extra = {}) => {
      res.writeHead(status, headersFor(isolation, { 'Content-Type': 'text/plain; charset=utf-8', ...extra }));
      res.end(req.method === 'HEAD' ? undefined : `${text}\n`);
      log(`${status} ${req.method} ${req.url}`);  // only unusual answers are logged
    };

    if (req.method !== 'GET' && req.method !== 'HEAD') {
      send(405, 'Method not allowed', { Allow: 'GET, HEAD' });
      return;
    }
    const { pathname } = new URL(req.url, `http://${HOST}`);
    let file = resolveInside(root, pathname);
    if (file === null) {
      send(403, 'Forbidden');
      return;
    }

    fs.stat(file, (statError, stat) => {
      if (!statError && stat.isDirectory()) {
        if (!pathname.endsWith('/')) {
          // Relative URLs in index.html must resolve inside the folder.
          send(301, 'Moved', { Location: `${pathname}/` });
          return;
        }
        file = path.join(file, 'index.html');
      }
      fs.stat(file, (error, fileStat) => {
        if (error || !fileStat.isFile()) {
          send(404, 'Not found');
          return;
        }
        const type = MIME_TYPES[path.extname(file).toLowerCase()] || 'application/octet-stream';
        res.writeHead(200, headersFor(isolation, { 'Content-Type': type, 'Content-Length': fileStat.size }));
        if (req.method === 'HEAD') {
          res.end();
          return;
        }
        const stream = fs.createReadStream(file);
        stream.on('error', () => res.destroy());
        stream.pipe(res);
      });
    });
  };
}

/**
 * Serves dir on 127.0.0.1:port (0 = any free port); log(line) hears every non-200 answer.
 * Resolves to { url, port, close }, where close() stops the server and drops open connections.
 */
export function startServer({ dir = DEFAULT_DIR, port = 8080, isolation = true, log = () => {} } = {}) {
  const root = path.resolve(dir);
  const server = http.createServer(handler(root, isolation, log));
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, HOST, () => {
      server.off('error', reject);
      const actualPort = server.address().port;
      const close = () => new Promise((done) => {
        server.close(() => done());
        server.closeAllConnections();  // browsers keep idle keep-alive connections open
      });
      resolve({ url: `http://${HOST}:${actualPort}/`, port: actualPort, close });
    });
  });
}

const USAGE = `usage: node web/serve.mjs [--dir DIR] [--port PORT] [--no-isolation]
  --dir DIR        folder to serve (default: build/web/dist in the repository)
  --port PORT      port on 127.0.0.1 (default 8080; 0 picks a free one)
  --no-isolation   do not send the COOP/COEP/CORP cross-origin isolation headers`;

function parseArgs(argv) {
  const options = { dir: DEFAULT_DIR, port: 8080, isolation: true };
  for (let i = 0; i < argv.length; ++i) {
    const arg = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${arg} needs a value`);
      return argv[++i];
    };
    if (arg === '--dir') options.dir = path.resolve(value());
    else if (arg === '--port') {
      const text = value();
      options.port = Number(text);
      if (!/^\d+$/.test(text) || options.port > 65535) throw new Error(`--port expects 0..65535, got "${text}"`);
    } else if (arg === '--no-isolation') options.isolation = false;
    else if (arg === '--help' || arg === '-h') options.help = true;
    else throw new Error(`unknown argument "${arg}"`);
  }
  return options;
}

async function main() {
  let options;
  try {
    options = parseArgs(process.argv.slice(2));
  } catch (e) {
    console.error(`serve: ${e.message}\n${USAGE}`);
    process.exit(2);
  }
  if (options.help) {
    console.log(USAGE);
    return;
  }
  if (!fs.existsSync(options.dir) || !fs.statSync(options.dir).isDirectory()) {
    console.error(`serve: ${options.dir} is not a folder (build the web target first, or pass --dir)`);
    process.exit(1);
  }
  if (!fs.existsSync(path.join(options.dir, 'index.html'))) {
    console.warn(`serve: warning: ${options.dir} has no index.html`);
  }

  let server;
  try {
    server = await startServer({ ...options, log: (line) => console.log(line) });
  } catch (e) {
    const reason = e.code === 'EADDRINUSE' ? `port ${options.port} is in use; pass --port with another one, or 0` : e.message;
    console.error(`serve: ${reason}`);
    process.exit(1);
  }
  console.log(`Serving ${options.dir} at ${server.url}`);
  if (!options.isolation) console.log('(without cross-origin isolation headers)');

  const stop = async () => {
    await server.close();
    process.exit(0);
  };
  process.once('SIGINT', stop);
  process.once('SIGTERM', stop);
}

if (process.argv[1] && fs.realpathSync(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main();
}
