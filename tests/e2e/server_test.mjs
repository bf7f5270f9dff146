#!/usr/bin/env node
// End-to-end test of the local server web/serve.mjs (no browser).
//
//   node tests/e2e/server_test.mjs [--verbose]
//
// Starts `node web/serve.mjs --dir TMP --port 0` over a temporary folder (with a file outside
// it and symlinks pointing there), sends raw requests over TCP (node:net) so that malformed
// request targets arrive as written, and checks each answer: a sane status, no
// protocol-relative Location, nothing from outside the folder. After every request the server
// must still answer a plain GET of index.html with its headers (COOP, COEP, CSP); a server that
// died is started again, so that every case is judged on its own. Only 127.0.0.1 is contacted.
// Ends with one line: "server e2e: N passed, M failed" (exit 1 if M > 0).
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SERVE = path.join(REPO_ROOT, 'web', 'serve.mjs');
const HOST = '127.0.0.1';
const REQUEST_TIMEOUT_MS = 5000;
const START_TIMEOUT_MS = 10000;
const VERBOSE = process.argv.includes('--verbose');

// ---- The served folder, and what lies outside it ------------------------------------------------

const SECRET = `outside-secret-${crypto.randomBytes(8).toString('hex')}`;
const INDEX = '<!doctype html><title>server test</title><p>index of the served folder</p>\n';
const BIG = crypto.randomBytes(64 * 1024);

function makeFolders() {
  const base = fs.mkdtempSync(path.join(os.tmpdir(), 'skyscape-server-test-'));
  const served = path.join(base, 'served');
  const outside = path.join(base, 'outside');
  fs.mkdirSync(served);
  fs.mkdirSync(outside);
  fs.writeFileSync(path.join(base, 'secret.txt'), `${SECRET}\n`);
  fs.writeFileSync(path.join(outside, 'secret.txt'), `${SECRET}\n`);
  fs.writeFileSync(path.join(outside, 'index.html'), `<p>${SECRET}</p>\n`);

  fs.writeFileSync(path.join(served, 'index.html'), INDEX);
  fs.writeFileSync(path.join(served, 'skyscape.wasm'), Buffer.from([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0]));
  fs.writeFileSync(path.join(served, 'big.bin'), BIG);
  fs.mkdirSync(path.join(served, 'assets'));
  fs.writeFileSync(path.join(served, 'assets', 'index.html'), '<p>assets</p>\n');
  fs.writeFileSync(path.join(served, 'assets', 'app.js'), 'console.log("app");\n');
  // A folder whose name looks like a host: "//evil.example" must not redirect there.
  fs.mkdirSync(path.join(served, 'evil.example'));
  fs.writeFileSync(path.join(served, 'evil.example', 'index.html'), '<p>a folder</p>\n');
  // Symlinks: out of the folder (refused), and one inside it (served).
  fs.symlinkSync(path.join(outside, 'secret.txt'), path.join(served, 'link-out.txt'));
  fs.symlinkSync(path.join(base, 'secret.txt'), path.join(served, 'link-up.txt'));
  fs.symlinkSync(outside, path.join(served, 'linkdir'));
  fs.mkdirSync(path.join(served, 'trap'));
  fs.symlinkSync(path.join(outside, 'index.html'), path.join(served, 'trap', 'index.html'));
  fs.symlinkSync('index.html', path.join(served, 'inside-link.html'));
  fs.writeFileSync(path.join(served, '.env'), `${SECRET}\n`);  // dotfiles are not served
  return { base, served };
}

// ---- The server process -----------------------------------------------------------------------

/* Starts serve.mjs on a free port; resolves to { child, port, output } once it says where it serves. */
function startServer(dir) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [SERVE, '--dir', dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    const output = [];
    let settled = false;
    const timer = setTimeout(() => finish(new Error(`serve.mjs did not start within ${START_TIMEOUT_MS / 1000} s`)), START_TIMEOUT_MS);
    function finish(error, port) {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      if (error) {
        child.kill('SIGKILL');
        reject(new Error(`${error.message}\n${output.join('')}`));
      } else {
        resolve({ child, port, output, exited: new Promise((done) => child.once('exit', done)) });
      }
    }
    const hear = (chunk) => {
      output.push(chunk.toString());
      if (output.length > 400) output.splice(0, output.length - 400);  // keep the last lines only
      const match = /Serving .* at http:\/\/127\.0\.0\.1:(\d+)\//.exec(output.join(''));
      if (match) finish(null, Number(match[1]));
    };
    child.stdout.on('data', hear);
    child.stderr.on('data', hear);
    child.on('exit', (code, signal) => finish(new Error(`serve.mjs exited (${signal || code}) before it served`)));
    child.on('error', (error) => finish(error));
  });
}

function alive(server) {
  return server.child.exitCode === null && server.child.signalCode === null;
}

async function stopServer(server) {
  if (!server || !alive(server)) return;
  server.child.kill('SIGTERM');
  const timer = setTimeout(() => server.child.kill('SIGKILL'), 3000);
  await server.exited;
  clearTimeout(timer);
}

// ---- Raw HTTP over TCP ------------------------------------------------------------------------

/*
 * Sends `METHOD TARGET HTTP/1.1` with a Host header (and extra header lines) as bytes, or raw
 * bytes as given, and reads the answer until the server closes the connection.
 * Resolves to { status, headers (lower-case names), body (Buffer), raw } or { closed: true }
 * when the connection closed without an answer.
 */
function rawRequest(port, { method = 'GET', target, headers = [], raw = null }) {
  return new Promise((resolve, reject) => {
    const socket = net.connect({ host: HOST, port });
    const chunks = [];
    const timer = setTimeout(() => {
      socket.destroy();
      reject(new Error(`no complete answer within ${REQUEST_TIMEOUT_MS / 1000} s`));
    }, REQUEST_TIMEOUT_MS);
    socket.on('connect', () => {
      const request = raw !== null ? raw
        : `${method} ${target} HTTP/1.1\r\nHost: ${HOST}:${port}\r\nConnection: close\r\n${headers.map((h) => `${h}\r\n`).join('')}\r\n`;
      // Not end(): Node's server drops a request whose client half-closes before the answer.
      socket.write(Buffer.from(request, 'latin1'));
    });
    socket.on('data', (chunk) => chunks.push(chunk));
    socket.on('error', (error) => {
      clearTimeout(timer);
      // A reset after (part of) an answer still counts as that answer.
      if (chunks.length > 0) resolve(parseResponse(Buffer.concat(chunks)));
      else if (error.code === 'ECONNRESET') resolve({ closed: true });
      else reject(error);
    });
    socket.on('close', () => {
      clearTimeout(timer);
      resolve(chunks.length > 0 ? parseResponse(Buffer.concat(chunks)) : { closed: true });
    });
  });
}

function parseResponse(data) {
  const end = data.indexOf('\r\n\r\n');
  const head = (end < 0 ? data : data.subarray(0, end)).toString('latin1');
  const body = end < 0 ? Buffer.alloc(0) : data.subarray(end + 4);
  const [statusLine, ...lines] = head.split('\r\n');
  const match = /^HTTP\/1\.[01] (\d{3})/.exec(statusLine);
  const headers = {};
  for (const line of lines) {
    const colon = line.indexOf(':');
    if (colon > 0) headers[line.slice(0, colon).trim().toLowerCase()] = line.slice(colon + 1).trim();
  }
  return { status: match ? Number(match[1]) : null, statusLine, headers, body, raw: data };
}

// ---- Checks -----------------------------------------------------------------------------------

const PAGE_CSP = (() => {
  const html = fs.readFileSync(path.join(REPO_ROOT, 'web', 'index.html'), 'utf8');
  const match = /<meta http-equiv="Content-Security-Policy"\s+content="([^"]+)"/.exec(html);
  return match ? match[1] : null;
})();

/* What every answer must be: a real HTTP answer, nothing from outside, no redirect off this server. */
function checkSane(res, { allow = [300, 499] } = {}) {
  assert.ok(!res.closed, 'the server closed the connection without answering');
  assert.ok(res.status !== null, `not an HTTP answer: ${JSON.stringify(res.statusLine)}`);
  assert.ok(res.status >= allow[0] && res.status <= allow[1], `status ${res.status} is not in ${allow[0]}..${allow[1]}`);
  assert.ok(!res.raw.includes(SECRET), 'the answer holds the contents of a file outside the served folder');
  const location = res.headers.location;
  if (location !== undefined) {
    assert.ok(location.startsWith('/') && !location.startsWith('//') && !location.startsWith('/\\'),
      `Location ${JSON.stringify(location)} is not a path on this server`);
    assert.ok(!/^[a-z][a-z0-9+.-]*:/i.test(location), `Location ${JSON.stringify(location)} names another origin`);
  }
  if ([301, 302, 303, 307, 308].includes(res.status)) assert.ok(location !== undefined, `a ${res.status} without Location`);
}

/* The page is still served, with the headers it needs. */
async function checkHealthy(port) {
  const res = await rawRequest(port, { target: '/index.html' });
  assert.equal(res.status, 200, `GET /index.html answered ${res.status ?? (res.closed ? 'nothing' : res.statusLine)}`);
  assert.equal(res.body.toString(), INDEX, 'GET /index.html did not return index.html');
  assert.equal(res.headers['content-type'], 'text/html; charset=utf-8');
  assert.equal(res.headers['cross-origin-opener-policy'], 'same-origin', 'no COOP header');
  assert.equal(res.headers['cross-origin-embedder-policy'], 'require-corp', 'no COEP header');
  assert.equal(res.headers['x-content-type-options'], 'nosniff', 'no nosniff header');
  assert.match(res.headers['content-security-policy'] || '', /default-src 'self'/, 'no CSP header');
  return res;
}

// ---- Cases ------------------------------------------------------------------------------------

const cases = [];
const test = (name, request, check) => cases.push({ name, request, check });
const status = (...expected) => (res) => {
  checkSane(res, { allow: [100, 599] });
  assert.ok(expected.includes(res.status), `status ${res.status}, expected ${expected.join(' or ')}`);
};
const client = (res) => checkSane(res, { allow: [400, 499] });
const redirectTo = (where) => (res) => {
  checkSane(res);
  assert.equal(res.status, 301);
  assert.equal(res.headers.location, where);
};

// Targets that threw in `new URL(...)`, uncaught, and took the server down.
test('GET //[', { target: '//[' }, client);
test('GET //a:99999/', { target: '//a:99999/' }, client);
test('GET http://[::1', { target: 'http://[::1' }, client);
test('GET /\\[', { target: '/\\[' }, client);
test('GET //%', { target: '//%' }, client);
test('GET http://a:99999/', { target: 'http://a:99999/' }, client);
test('GET http://[::1]:99999/index.html', { target: 'http://[::1]:99999/index.html' }, client);
test('GET //[::1]/', { target: '//[::1]/' }, client);
test('GET /%', { target: '/%' }, status(400));
test('GET /%zz/index.html', { target: '/%zz/index.html' }, status(400));
test('GET /\\\\evil.example/', { target: '/\\\\evil.example/' }, client);
test('GET ?only-a-query', { target: '?only-a-query' }, client);
test('GET mailto:x@y (not http)', { target: 'mailto:x@y' }, client);
test('OPTIONS *', { method: 'OPTIONS', target: '*' }, client);
test('CONNECT 127.0.0.1:1', { method: 'CONNECT', target: '127.0.0.1:1' }, client);
test('a request line that is not HTTP', { raw: 'HELLO\r\n\r\n' }, client);
test('a header line without a colon', { raw: `GET / HTTP/1.1\r\nHost: ${HOST}\r\nno colon here\r\n\r\n` }, client);

// Absolute-form keeps only its path: no redirect to the host it names.
test('GET http://[::1]/index.html (absolute form)', { target: 'http://[::1]/index.html' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.body.toString(), INDEX);
});
test('GET http://evil.example/assets (absolute form)', { target: 'http://evil.example/assets' }, redirectTo('/assets/'));

// Leaving the folder: ".." in every spelling, NUL bytes, symlinks.
test('GET /../secret.txt', { target: '/../secret.txt' }, client);
test('GET /../../../../../../etc/passwd', { target: '/../../../../../../etc/passwd' }, client);
test('GET /assets/../../secret.txt', { target: '/assets/../../secret.txt' }, client);
test('GET /%2e%2e/secret.txt', { target: '/%2e%2e/secret.txt' }, client);
test('GET /%2E%2E%2Fsecret.txt', { target: '/%2E%2E%2Fsecret.txt' }, client);
test('GET /..%2f..%2fsecret.txt', { target: '/..%2f..%2fsecret.txt' }, client);
test('GET /..%5csecret.txt', { target: '/..%5csecret.txt' }, client);
test('GET /%252e%252e/secret.txt (double-encoded)', { target: '/%252e%252e/secret.txt' }, client);
test('GET /outside/secret.txt via //', { target: '//../outside/secret.txt' }, client);
test('GET http://x/../secret.txt', { target: 'http://x/../secret.txt' }, client);
test('GET /index.html%00.txt', { target: '/index.html%00.txt' }, status(400));
test('GET /%00', { target: '/%00' }, status(400));
test('GET /link-out.txt (symlink out of the folder)', { target: '/link-out.txt' }, status(403, 404));
test('GET /link-up.txt (symlink to the parent folder)', { target: '/link-up.txt' }, status(403, 404));
test('GET /linkdir/secret.txt (through a symlinked folder)', { target: '/linkdir/secret.txt' }, status(403, 404));
test('GET /linkdir/ (a symlinked folder)', { target: '/linkdir/' }, status(403, 404));
test('GET /linkdir (a symlinked folder, no slash)', { target: '/linkdir' }, status(403, 404));
test('GET /trap/ (its index.html links out)', { target: '/trap/' }, status(403, 404));
test('HEAD /link-out.txt', { method: 'HEAD', target: '/link-out.txt' }, status(403, 404));
test('GET /link-out.txt with a Range', { target: '/link-out.txt', headers: ['Range: bytes=0-5'] }, status(403, 404));
test('GET /inside-link.html (symlink inside the folder is served)', { target: '/inside-link.html' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.body.toString(), INDEX);
});

test('GET /.env (a dotfile)', { target: '/.env' }, status(403, 404));
test('GET /%2eenv (a dotfile, encoded)', { target: '/%2eenv' }, status(403, 404));

// Long paths.
test('GET a 4000-character path', { target: `/${'a'.repeat(4000)}` }, status(404));
test('GET a path of 2000 folders', { target: `/${'a/'.repeat(2000)}index.html` }, status(404));
test('GET a 20000-character path (over the header limit)', { target: `/${'a'.repeat(20000)}` }, client);
test('GET 300 ".." segments', { target: `/${'../'.repeat(300)}etc/passwd` }, client);

// "//" paths: never a protocol-relative redirect.
test('GET //assets', { target: '//assets' }, redirectTo('/assets/'));
test('GET ///assets', { target: '///assets' }, redirectTo('/assets/'));
test('GET //evil.example', { target: '//evil.example' }, redirectTo('/evil.example/'));
test('GET //evil.example/', { target: '//evil.example/' }, status(200));
test('GET /%2F%2Fevil.example', { target: '/%2F%2Fevil.example' }, (res) => {
  checkSane(res);
  assert.equal(res.status, 301);
});
test('GET /%2f/evil.example', { target: '/%2f/evil.example' }, (res) => checkSane(res));
test('GET //index.html', { target: '//index.html' }, status(200));
test('GET /assets', { target: '/assets' }, redirectTo('/assets/'));
test('GET /assets?x=1', { target: '/assets?x=1' }, redirectTo('/assets/?x=1'));

// Ordinary requests still do what they should.
test('GET / serves index.html', { target: '/' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.body.toString(), INDEX);
  assert.equal(res.headers['cache-control'], 'no-cache');
});
test('GET /assets/ serves its index.html', { target: '/assets/' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.body.toString(), '<p>assets</p>\n');
});
test('GET /skyscape.wasm is application/wasm', { target: '/skyscape.wasm' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.headers['content-type'], 'application/wasm');
  assert.equal(res.body.length, 8);
});
test('GET /assets/app.js is JavaScript', { target: '/assets/app.js' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.headers['content-type'], 'text/javascript; charset=utf-8');
});
test('GET /index.html?x=% (a bad query is not our business)', { target: '/index.html?x=%' }, status(200));
test('GET /missing.html', { target: '/missing.html' }, status(404));
test('GET /index.html/ (a file is not a folder)', { target: '/index.html/' }, status(404));
test('HEAD /index.html', { method: 'HEAD', target: '/index.html' }, (res) => {
  checkSane(res, { allow: [200, 200] });
  assert.equal(res.body.length, 0, 'HEAD answered with a body');
  assert.equal(Number(res.headers['content-length']), Buffer.byteLength(INDEX));
  assert.equal(res.headers['cross-origin-opener-policy'], 'same-origin');
});
test('GET /big.bin with Range: bytes=10-19', { target: '/big.bin', headers: ['Range: bytes=10-19'] }, (res) => {
  checkSane(res, { allow: [206, 206] });
  assert.equal(res.headers['content-range'], `bytes 10-19/${BIG.length}`);
  assert.deepEqual(res.body, BIG.subarray(10, 20));
});
test('GET /big.bin with Range: bytes=-5', { target: '/big.bin', headers: ['Range: bytes=-5'] }, (res) => {
  checkSane(res, { allow: [206, 206] });
  assert.deepEqual(res.body, BIG.subarray(BIG.length - 5));
});
test('GET /big.bin with a Range past its end', { target: '/big.bin', headers: ['Range: bytes=999999999-'] }, status(416));
test('GET /big.bin with a malformed Range', { target: '/big.bin', headers: ['Range: bytes=a-b'] }, (res) => {
  checkSane(res, { allow: [200, 200] });  // an unparseable Range is ignored (RFC 9110)
  assert.equal(res.body.length, BIG.length);
});
test('GET /big.bin with 100 Ranges', { target: '/big.bin', headers: [`Range: bytes=${Array.from({ length: 100 }, (_, i) => `${i}-${i}`).join(',')}`] },
  status(200, 206, 416));
test('POST /index.html is refused', { method: 'POST', target: '/index.html', headers: ['Content-Length: 0'] }, (res) => {
  checkSane(res);
  assert.equal(res.status, 405);
  assert.match(res.headers.allow || '', /GET/);
});
test('DELETE /index.html is refused', { method: 'DELETE', target: '/index.html' }, status(405));
test('GET /index.html with If-None-Match of its ETag', null, async (port) => {
  const first = await rawRequest(port, { target: '/index.html' });
  assert.ok(first.headers.etag, 'no ETag');
  const res = await rawRequest(port, { target: '/index.html', headers: [`If-None-Match: ${first.headers.etag}`] });
  checkSane(res, { allow: [304, 304] });
  assert.equal(res.body.length, 0);
});
test('the CSP header is the one in web/index.html', null, async (port) => {
  const res = await checkHealthy(port);
  assert.ok(PAGE_CSP, 'web/index.html has no CSP <meta>');
  assert.equal(res.headers['content-security-policy'], PAGE_CSP);
});
test('an error page has the isolation headers too', { target: '/missing.html' }, (res) => {
  checkSane(res, { allow: [404, 404] });
  assert.equal(res.headers['cross-origin-embedder-policy'], 'require-corp');
  assert.equal(res.headers['x-content-type-options'], 'nosniff');
  assert.ok(!/\bat \S+:\d+:\d+|node_modules|\/tmp\//.test(res.body.toString()), 'the error page shows a stack trace or paths');
});

// ---- Runner -----------------------------------------------------------------------------------

async function main() {
  const { base, served } = makeFolders();
  let server = null;
  let passed = 0, failed = 0;
  let interrupted = false;
  const onSignal = () => { interrupted = true; };
  process.once('SIGINT', onSignal);
  process.once('SIGTERM', onSignal);
  try {
    server = await startServer(served);
    console.log(`serving a temporary folder at http://${HOST}:${server.port}/ (${process.version})`);
    for (const c of cases) {
      if (interrupted) break;
      let failure = null;
      let answer = '';
      try {
        if (c.request) {
          const res = await rawRequest(server.port, c.request);
          answer = res.closed ? 'connection closed' : `${res.status}${res.headers.location ? ` Location: ${res.headers.location}` : ''}`;
          c.check(res);
        } else {
          await c.check(server.port);
        }
      } catch (e) {
        failure = e;
      }
      // Whatever the case did, the server must still be there and serve the page.
      if (!failure) {
        try {
          await checkHealthy(server.port);
        } catch (e) {
          failure = new Error(`afterwards: ${e.message}`);
        }
      }
      // A server that crashes may take a moment to exit: wait for it (boundedly) before judging.
      if (failure) await Promise.race([server.exited, new Promise((resolve) => setTimeout(resolve, 2000))]);
      if (!alive(server)) {
        const said = server.output.join('').trim().split('\n').slice(-6).join('\n         ');
        failure = new Error(`the server died (exit ${server.child.exitCode ?? server.child.signalCode}):\n         ${said}`);
        server = await startServer(served);
      }
      if (failure) {
        ++failed;
        console.log(`FAIL ${c.name}${answer ? ` -> ${answer}` : ''}\n       ${String(failure.message).split('\n').join('\n       ')}`);
      } else {
        ++passed;
        console.log(`ok   ${c.name}${answer ? ` -> ${answer}` : ''}`);
      }
    }
    if (VERBOSE) console.log(`server said:\n${server.output.join('')}`);
  } catch (e) {
    console.log(`FAIL setting up: ${e.message}`);
    ++failed;
  } finally {
    await stopServer(server);
    fs.rmSync(base, { recursive: true, force: true });
  }
  if (interrupted) console.log('interrupted');
  console.log(`server e2e: ${passed} passed, ${failed} failed`);
  process.exit(failed > 0 || interrupted ? 1 : 0);
}

main();
