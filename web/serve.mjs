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
import finalhandler from 'finalhandler';
import serveStatic from 'serve-static';

const HOST = '127.0.0.1';
const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const DEFAULT_DIR = path.join(REPO_ROOT, 'build', 'web', 'dist');

// serve-static (with send) maps request paths to files, answers ranges, HEAD, ETag and
// If-Modified-Since, and refuses malformed or escaping paths (400, 403); finalhandler writes
// the error pages. What is ours: the headers below, the request-target checks, symlinks and
// what is neither a file nor a folder.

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

// The same policy as the <meta> in web/index.html; as a header it also covers worker scripts.
// Error pages get finalhandler's stricter "default-src 'none'".
export const CONTENT_SECURITY_POLICY = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; " +
  "style-src 'self'; img-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'";

function setCommonHeaders(res, isolation) {
  res.setHeader('Cache-Control', 'no-cache');
  res.setHeader('X-Content-Type-Options', 'nosniff');
  res.setHeader('Content-Security-Policy', CONTENT_SECURITY_POLICY);
  if (isolation) {
    res.setHeader('Cross-Origin-Opener-Policy', 'same-origin');
    res.setHeader('Cross-Origin-Embedder-Policy', 'require-corp');
    res.setHeader('Cross-Origin-Resource-Policy', 'same-origin');
  }
}

const httpError = (status) => Object.assign(new Error(http.STATUS_CODES[status]), { status, expose: true });

/*
 * The request target as an origin-form path ("/a/b?q"), or null (400) for one we do not take:
 * absolute-form ("http://host/a") keeps only its path and query, other forms are refused, and
 * so is a raw backslash (browsers send "/" or "%5C"; some parsers read "\" as "/"). Leading
 * slashes collapse to one, so that "//host/" can never come back as a protocol-relative Location.
 */
function originForm(target) {
  let pathAndQuery = target;
  if (!target.startsWith('/')) {
    let url;
    try {
      url = new URL(target);
    } catch {
      return null;
    }
    if (url.protocol !== 'http:' && url.protocol !== 'https:') return null;
    pathAndQuery = `${url.pathname}${url.search}`;
  }
  if (pathAndQuery.includes('\\')) return null;
  return pathAndQuery.replace(/^\/+/, '/');
}

const UP_PATH = /(?:^|[\\/])\.\.(?:[\\/]|$)/;

/* The file send() will look at for pathname (as it maps it), or null where send refuses the path. */
function fileFor(root, pathname) {
  let decoded;
  try {
    decoded = decodeURIComponent(pathname);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const relative = decoded ? path.normalize(`.${path.sep}${decoded}`) : decoded;
  if (UP_PATH.test(relative)) return null;
  return path.normalize(path.join(root, relative));
}

const isInside = (realRoot, real) => real === realRoot || real.startsWith(realRoot + path.sep);

/*
 * Whether file (or, for a folder, its index.html) is to be answered as not there: a symlink, or
 * inside one, that leads out of realRoot, or neither a file nor a folder (a FIFO, a device, a
 * socket: opening a FIFO waits for a writer, and each such wait holds one of libuv's few threads).
 */
async function refused(realRoot, file) {
  for (const candidate of [file, path.join(file, 'index.html')]) {
    let real;
    let stats;
    try {
      real = await fs.promises.realpath(candidate);
      stats = await fs.promises.stat(real);  // stat opens nothing
    } catch {
      return false;  // not there (or not readable): serve-static answers that
    }
    if (!isInside(realRoot, real)) return true;
    if (!stats.isDirectory()) return !stats.isFile();
  }
  return false;
}

function handler(root, isolation, log) {
  let realRoot = root;
  try {
    realRoot = fs.realpathSync(root);
  } catch {
    // A folder that is not there (yet): every answer is 404.
  }
  const serve = serveStatic(root, {
    fallthrough: false,  // every failure goes to finalhandler below (405 is answered in serve-static)
    cacheControl: false,  // ours: no-cache, so a rebuilt page is fetched again (ETag, Last-Modified)
    index: ['index.html'],
    setHeaders: (res, file) => {
      const type = MIME_TYPES[path.extname(file).toLowerCase()];
      if (type) res.setHeader('Content-Type', type);
      // Checked before serving already; this catches a symlink made since, or a path mapped
      // differently: the connection is dropped rather than a file from outside being sent.
      let real = null;
      try {
        real = fs.realpathSync(file);
      } catch {
        real = null;
      }
      if (real === null || !isInside(realRoot, real)) {
        log(`refused ${JSON.stringify(file)}: it leads out of the served folder`);
        res.destroy();
      }
    },
  });

  return (req, res) => {
    const asSent = req.url;
    res.on('finish', () => {
      // Only unusual answers are logged (not files, ranges of them, or "not modified").
      if (![200, 206, 304].includes(res.statusCode)) log(`${res.statusCode} ${req.method} ${asSent.slice(0, 200)}`);
    });
    const done = finalhandler(req, res, { env: 'production' });  // no stack traces in answers
    setCommonHeaders(res, isolation);
    try {
      const target = originForm(req.url);
      if (target === null) {
        done(httpError(400));
        return;
      }
      req.url = target;
      const file = fileFor(root, target.split('?')[0]);
      const checked = file === null ? Promise.resolve(false) : refused(realRoot, file);
      checked.then((refuse) => {
        if (refuse) done(httpError(404));  // a symlink to elsewhere, a FIFO: as if it were not there
        else serve(req, res, done);
      }).catch(done);
    } catch (e) {
      done(e);
    }
  };
}

/**
 * Serves dir on 127.0.0.1:port (0 = any free port); log(line) hears every answer other than a
 * file (200, 206 or 304) and every symlink refused.
 * Resolves to { url, port, close }, where close() stops the server and drops open connections.
 */
export function startServer({ dir = DEFAULT_DIR, port = 8080, isolation = true, log = () => {} } = {}) {
  const root = path.resolve(dir);
  const server = http.createServer(handler(root, isolation, log));
  // CONNECT (a proxy's method) does not reach the handler; without this the connection just closes.
  server.on('connect', (req, socket) => {
    log(`405 ${req.method} ${req.url.slice(0, 200)}`);
    socket.end('HTTP/1.1 405 Method Not Allowed\r\nAllow: GET, HEAD\r\nContent-Length: 0\r\nConnection: close\r\n\r\n');
  });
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
