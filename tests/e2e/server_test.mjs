#!/usr/bin/env node
// End-to-end test of the local server web/serve.mjs (no browser).
//
//   node tests/e2e/server_test.mjs [--out DIR] [--only malformed,traversal,...]
//
// Starts `node web/serve.mjs --dir TMP --port 0` over a temporary folder (with a file outside
// it and symlinks pointing there), sends raw requests over TCP (node:net) so that malformed
// request targets arrive as written, and checks each answer: a sane status, no
// protocol-relative Location, nothing from outside the folder. Each test is a group of such
// cases, and every case is judged on its own: after it the server must still answer a plain GET
// of index.html with its headers (COOP, COEP, CSP), and a server that died is started again.
// A test fails if one of its cases does; each case's answer is a note under the test. Only
// 127.0.0.1 is contacted. OUT (default build/server-e2e) receives one log per test: each request,
// the status line and headers of its answer, and what the server printed meanwhile. Requests
// and the server's start have safety-net timeouts (5 s and 10 s, x SKYSCAPE_E2E_TIMEOUT_SCALE).
// Ends with one line: "server e2e: N passed, M failed" (exit 1 if M > 0).
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { sleep } from './processes.mjs';
import { REPO_ROOT, runSuite, scaled, test } from './runner.mjs';

const SERVE = path.join(REPO_ROOT, 'web', 'serve.mjs');
const HOST = '127.0.0.1';
const REQUEST_TIMEOUT_MS = scaled(5000);
const START_TIMEOUT_MS = scaled(10000);
const EXIT_WAIT_MS = scaled(2000);  // how long a server that answered wrongly may take to die
const STOP_WAIT_MS = scaled(3000);  // SIGTERM, then SIGKILL after this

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
  // Neither files nor folders: a FIFO (opening it waits for a writer), a link to it, a folder whose index.html is one.
  execFileSync('mkfifo', [path.join(served, 'pipe.txt')]);
  fs.symlinkSync('pipe.txt', path.join(served, 'link-pipe.txt'));
  fs.mkdirSync(path.join(served, 'pipes'));
  execFileSync('mkfifo', [path.join(served, 'pipes', 'index.html')]);
  return { base, served };
}

// ---- The server process -----------------------------------------------------------------------

/*
 * Starts serve.mjs on a free port; resolves to { child, port, output, exited } once it says
 * where it serves. Everything it prints also goes to hear(text).
 */
function startServer(dir, hear = () => {}) {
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
    const listen = (chunk) => {
      hear(chunk.toString());
      output.push(chunk.toString());
      if (output.length > 400) output.splice(0, output.length - 400);  // keep the last lines only
      const match = /Serving .* at http:\/\/127\.0\.0\.1:(\d+)\//.exec(output.join(''));
      if (match) finish(null, Number(match[1]));
    };
    child.stdout.on('data', listen);
    child.stderr.on('data', listen);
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
  const timer = setTimeout(() => server.child.kill('SIGKILL'), STOP_WAIT_MS);
  await server.exited;
  clearTimeout(timer);
}

// ---- Raw HTTP over TCP ------------------------------------------------------------------------

/* The bytes of a request: `METHOD TARGET HTTP/1.1` with a Host header (and extra header lines), or raw as given. */
const requestText = (port, { method = 'GET', target, headers = [], raw = null }) => (raw !== null ? raw
  : `${method} ${target} HTTP/1.1\r\nHost: ${HOST}:${port}\r\nConnection: close\r\n${headers.map((h) => `${h}\r\n`).join('')}\r\n`);

/*
 * Sends a request (see requestText) and reads the answer until the server closes the connection.
 * Resolves to { status, statusLine, headers (lower-case names), body (Buffer), raw } or
 * { closed: true } when the connection closed without an answer.
 */
function rawRequest(port, request) {
  return new Promise((resolve, reject) => {
    const socket = net.connect({ host: HOST, port });
    const chunks = [];
    const timer = setTimeout(() => {
      socket.destroy();
      reject(new Error(`no complete answer within ${REQUEST_TIMEOUT_MS / 1000} s`));
    }, REQUEST_TIMEOUT_MS);
    socket.on('connect', () => {
      // Not end(): Node's server drops a request whose client half-closes before the answer.
      socket.write(Buffer.from(requestText(port, request), 'latin1'));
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
  return { status: match ? Number(match[1]) : null, statusLine, headers, headLines: lines, body, raw: data };
}

/* An answer in a few words, for the notes: "301 Location: /assets/". */
const showAnswer = (res) => (res.closed ? 'connection closed'
  : `${res.status ?? JSON.stringify(res.statusLine)}${res.headers.location ? ` Location: ${res.headers.location}` : ''}`);

/* A line for a test's log: control and non-ASCII bytes escaped, a long one shortened. */
const logLine = (prefix, line) => {
  const shown = `${prefix}${line.replace(/[^\x20-\x7e]/g, (c) => `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`)}`;
  return shown.length > 300 ? `${shown.slice(0, 300)}... (${line.length} characters)` : shown;
};

/* A request as lines for a test's log. */
function logRequest(lines, port, request) {
  const sent = requestText(port, request).split('\r\n');
  while (sent.length > 1 && sent.at(-1) === '') sent.pop();
  lines.push(...sent.map((line) => logLine('> ', line)));
}

/* An answer as lines for a test's log: its status line and headers. */
function logAnswer(lines, res) {
  if (res.closed) lines.push('< (closed without an answer)');
  else lines.push(...[res.statusLine, ...res.headLines].map((line) => logLine('< ', line)), `< (${res.body.length} bytes of body)`);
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

/* The page is still served, with the headers it needs; send(request) resolves to the answer. */
async function checkHealthy(send) {
  const res = await send({ target: '/index.html' });
  assert.equal(res.status, 200, `GET /index.html answered ${res.status ?? (res.closed ? 'nothing' : res.statusLine)}`);
  assert.equal(res.body.toString(), INDEX, 'GET /index.html did not return index.html');
  assert.equal(res.headers['content-type'], 'text/html; charset=utf-8');
  assert.equal(res.headers['cross-origin-opener-policy'], 'same-origin', 'no COOP header');
  assert.equal(res.headers['cross-origin-embedder-policy'], 'require-corp', 'no COEP header');
  assert.equal(res.headers['x-content-type-options'], 'nosniff', 'no nosniff header');
  assert.match(res.headers['content-security-policy'] || '', /default-src 'self'/, 'no CSP header');
  return res;
}

// What an answer must be, beyond checkSane.
/* One of these statuses. */
const status = (...expected) => (res) => {
  checkSane(res, { allow: [100, 599] });
  assert.ok(expected.includes(res.status), `status ${res.status}, expected ${expected.join(' or ')}`);
};
/* A client error (4xx). */
const client = (res) => checkSane(res, { allow: [400, 499] });
/* Exactly this status, and whatever more(res) checks. */
const answers = (code, more = () => {}) => (res) => {
  checkSane(res, { allow: [code, code] });
  more(res);
};
/* A 301 to this path on this server. */
const redirectTo = (where) => answers(301, (res) => assert.equal(res.headers.location, where));
/* 200 with the served folder's index.html. */
const servesIndex = (more = () => {}) => answers(200, (res) => {
  assert.equal(res.body.toString(), INDEX);
  more(res);
});

// ---- Running the cases --------------------------------------------------------------------------

/*
 * The cases of one request each, all judged by check. A request is a GET target, or
 * { method, target, headers, raw } with a name (default: method and target) or a note after it.
 */
const each = (check, ...requests) => requests.map((r) => {
  const request = typeof r === 'string' ? { target: r } : r;
  const name = request.name ?? `${request.method ?? 'GET'} ${request.target}${request.note ? ` (${request.note})` : ''}`;
  return { name, request, check };
});

/*
 * Runs one case against env.server: { name, request, check(res) } or { name, run(send) }, where
 * send(request) resolves to an answer. Then the server must still serve the page; one that died
 * is started again. Resolves to { failure, answer }.
 */
async function judge(env, lines, c) {
  const port = env.server.port;
  const send = async (request) => {
    logRequest(lines, port, request);
    const res = await rawRequest(port, request);
    logAnswer(lines, res);
    return res;
  };
  let failure = null;
  let answer = '';
  try {
    if (c.request) {
      const res = await send(c.request);
      answer = showAnswer(res);
      c.check(res);
    } else {
      await c.run(send);
    }
  } catch (e) {
    failure = e;
  }
  // Whatever the case did, the server must still be there and serve the page.
  if (!failure) {
    try {
      await checkHealthy((request) => rawRequest(port, request));
    } catch (e) {
      failure = new Error(`afterwards: ${e.message}`);
    }
  }
  // A server that crashes may take a moment to exit: wait for it (boundedly) before judging.
  if (failure) await Promise.race([env.server.exited, sleep(EXIT_WAIT_MS)]);
  if (!alive(env.server)) {
    const { child, output } = env.server;
    const said = output.join('').trim().split('\n').slice(-6).join('\n  ');
    failure = new Error(`the server died (exit ${child.exitCode ?? child.signalCode}):\n  ${said}`);
    lines.push('(the server died: starting it again)');
    env.server = await startServer(env.served, env.hear);
  }
  return { failure, answer };
}

/* Registers a test of these cases: it fails if any of them fails, and notes every answer. */
function cases(name, list) {
  test(name, async (t) => {
    const failed = [];
    for (const c of list) {
      if (t.interrupted()) throw new Error(`interrupted after ${list.indexOf(c)} of ${list.length} cases`);
      t.lines.push(`== ${c.name}`);
      const { failure, answer } = await judge(t.env, t.lines, c);
      const head = `${failure ? 'FAIL' : 'ok  '} ${c.name}${answer ? ` -> ${answer}` : ''}`;
      t.note(failure ? `${head}\n            ${String(failure.message).split('\n').join('\n            ')}` : head);
      t.lines.push(failure ? `FAIL: ${failure.message}` : 'ok');
      if (failure) failed.push(c.name);
    }
    assert.ok(failed.length === 0, `${failed.length} of ${list.length} cases failed: ${failed.join('; ')}`);
  });
}

// ---- Tests ------------------------------------------------------------------------------------

cases('malformed: request targets and lines that once took the server down', [
  // Targets that threw in `new URL(...)`, uncaught.
  ...each(client, '//[', '//a:99999/', 'http://[::1', '/\\[', '//%', 'http://a:99999/', 'http://[::1]:99999/index.html',
    '//[::1]/'),
  ...each(status(400), '/%', '/%zz/index.html'),
  ...each(client, '/\\\\evil.example/', '?only-a-query', { target: 'mailto:x@y', note: 'not http' },
    { method: 'OPTIONS', target: '*' }, { method: 'CONNECT', target: '127.0.0.1:1' },
    { name: 'a request line that is not HTTP', raw: 'HELLO\r\n\r\n' },
    { name: 'a header line without a colon', raw: `GET / HTTP/1.1\r\nHost: ${HOST}\r\nno colon here\r\n\r\n` }),
]);

cases('absolute: the absolute form keeps only its path, no redirect to the host it names', [
  ...each(servesIndex(), { target: 'http://[::1]/index.html', note: 'absolute form' }),
  ...each(redirectTo('/assets/'), { target: 'http://evil.example/assets', note: 'absolute form' }),
]);

cases('traversal: ".." in every spelling and NUL bytes do not leave the folder', [
  ...each(client, '/../secret.txt', '/../../../../../../etc/passwd', '/assets/../../secret.txt', '/%2e%2e/secret.txt',
    '/%2E%2E%2Fsecret.txt', '/..%2f..%2fsecret.txt', '/..%5csecret.txt', { target: '/%252e%252e/secret.txt', note: 'double-encoded' },
    { name: 'GET /outside/secret.txt via //', target: '//../outside/secret.txt' }, 'http://x/../secret.txt'),
  ...each(status(400), '/index.html%00.txt', '/%00'),
]);

cases('symlinks: a link out of the folder is refused, one inside it is served', [
  ...each(status(403, 404), { target: '/link-out.txt', note: 'symlink out of the folder' },
    { target: '/link-up.txt', note: 'symlink to the parent folder' },
    { target: '/linkdir/secret.txt', note: 'through a symlinked folder' }, { target: '/linkdir/', note: 'a symlinked folder' },
    { target: '/linkdir', note: 'a symlinked folder, no slash' }, { target: '/trap/', note: 'its index.html links out' },
    { method: 'HEAD', target: '/link-out.txt' },
    { name: 'GET /link-out.txt with a Range', target: '/link-out.txt', headers: ['Range: bytes=0-5'] }),
  ...each(servesIndex(), { target: '/inside-link.html', note: 'symlink inside the folder is served' }),
]);

// More requests for a FIFO than libuv has threads (4): once they all waited, so did every file.
cases('special: a FIFO, a link to one or a folder whose index.html is one is not there, and never waited on', [
  ...each(status(404), ...Array.from({ length: 5 }, (_, i) => ({ target: '/pipe.txt', note: `a FIFO, request ${i + 1}` })),
    { method: 'HEAD', target: '/pipe.txt' }, { name: 'GET /pipe.txt with a Range', target: '/pipe.txt', headers: ['Range: bytes=0-5'] },
    { target: '/link-pipe.txt', note: 'a symlink to a FIFO' }, { target: '/pipes/', note: 'its index.html is a FIFO' },
    { target: '/pipes', note: 'the same folder, no slash' }, { target: '/pipes/index.html', note: 'a FIFO named index.html' }),
]);

cases('dotfiles: are not served', each(status(403, 404), { target: '/.env', note: 'a dotfile' },
  { target: '/%2eenv', note: 'a dotfile, encoded' }));

cases('long: long paths', [
  ...each(status(404), { name: 'GET a 4000-character path', target: `/${'a'.repeat(4000)}` },
    { name: 'GET a path of 2000 folders', target: `/${'a/'.repeat(2000)}index.html` }),
  ...each(client, { name: 'GET a 20000-character path (over the header limit)', target: `/${'a'.repeat(20000)}` },
    { name: 'GET 300 ".." segments', target: `/${'../'.repeat(300)}etc/passwd` }),
]);

cases('slashes: "//" paths never redirect protocol-relative', [
  ...each(redirectTo('/assets/'), '//assets', '///assets'),
  ...each(redirectTo('/evil.example/'), '//evil.example'),
  ...each(status(200), '//evil.example/'),
  ...each(answers(301), '/%2F%2Fevil.example'),
  ...each((res) => checkSane(res), '/%2f/evil.example'),
  ...each(status(200), '//index.html'),
  ...each(redirectTo('/assets/'), '/assets'),
  ...each(redirectTo('/assets/?x=1'), '/assets?x=1'),
]);

cases('files: ordinary requests still do what they should', [
  ...each(servesIndex((res) => assert.equal(res.headers['cache-control'], 'no-cache')), { name: 'GET / serves index.html', target: '/' }),
  ...each(answers(200, (res) => assert.equal(res.body.toString(), '<p>assets</p>\n')),
    { name: 'GET /assets/ serves its index.html', target: '/assets/' }),
  ...each(answers(200, (res) => {
    assert.equal(res.headers['content-type'], 'application/wasm');
    assert.equal(res.body.length, 8);
  }), { name: 'GET /skyscape.wasm is application/wasm', target: '/skyscape.wasm' }),
  ...each(answers(200, (res) => assert.equal(res.headers['content-type'], 'text/javascript; charset=utf-8')),
    { name: 'GET /assets/app.js is JavaScript', target: '/assets/app.js' }),
  ...each(status(200), { target: '/index.html?x=%', note: 'a bad query is not our business' }),
  ...each(status(404), '/missing.html', { target: '/index.html/', note: 'a file is not a folder' }),
]);

cases('methods: HEAD answers without a body, POST and DELETE are refused', [
  ...each(answers(200, (res) => {
    assert.equal(res.body.length, 0, 'HEAD answered with a body');
    assert.equal(Number(res.headers['content-length']), Buffer.byteLength(INDEX));
    assert.equal(res.headers['cross-origin-opener-policy'], 'same-origin');
  }), { method: 'HEAD', target: '/index.html' }),
  ...each(answers(405, (res) => assert.match(res.headers.allow || '', /GET/)),
    { name: 'POST /index.html is refused', method: 'POST', target: '/index.html', headers: ['Content-Length: 0'] }),
  ...each(status(405), { name: 'DELETE /index.html is refused', method: 'DELETE', target: '/index.html' }),
]);

const range = (spec, name = `with Range: ${spec}`) => ({ name: `GET /big.bin ${name}`, target: '/big.bin', headers: [`Range: ${spec}`] });
cases('range: byte ranges of a file', [
  ...each(answers(206, (res) => {
    assert.equal(res.headers['content-range'], `bytes 10-19/${BIG.length}`);
    assert.deepEqual(res.body, BIG.subarray(10, 20));
  }), range('bytes=10-19')),
  ...each(answers(206, (res) => assert.deepEqual(res.body, BIG.subarray(BIG.length - 5))), range('bytes=-5')),
  ...each(status(416), range('bytes=999999999-', 'with a Range past its end')),
  // An unparseable Range is ignored (RFC 9110).
  ...each(answers(200, (res) => assert.equal(res.body.length, BIG.length)), range('bytes=a-b', 'with a malformed Range')),
  ...each(status(200, 206, 416), range(`bytes=${Array.from({ length: 100 }, (_, i) => `${i}-${i}`).join(',')}`, 'with 100 Ranges')),
]);

cases('headers: ETag, the page\'s CSP, and an error page\'s headers', [
  {
    name: 'GET /index.html with If-None-Match of its ETag',
    run: async (send) => {
      const first = await send({ target: '/index.html' });
      assert.ok(first.headers.etag, 'no ETag');
      const res = await send({ target: '/index.html', headers: [`If-None-Match: ${first.headers.etag}`] });
      answers(304)(res);
      assert.equal(res.body.length, 0);
    },
  },
  {
    name: 'the CSP header is the one in web/index.html',
    run: async (send) => {
      const res = await checkHealthy(send);
      assert.ok(PAGE_CSP, 'web/index.html has no CSP <meta>');
      assert.equal(res.headers['content-security-policy'], PAGE_CSP);
    },
  },
  ...each(answers(404, (res) => {
    assert.equal(res.headers['cross-origin-embedder-policy'], 'require-corp');
    assert.equal(res.headers['x-content-type-options'], 'nosniff');
    assert.ok(!/\bat \S+:\d+:\d+|node_modules|\/tmp\//.test(res.body.toString()), 'the error page shows a stack trace or paths');
  }), { name: 'an error page has the isolation headers too', target: '/missing.html' }),
]);

runSuite({
  suite: 'server',
  script: 'server_test',
  options: [],
  defaultOut: path.join(REPO_ROOT, 'build', 'server-e2e'),
  logPrefix: 'log',
  async setup(options, env) {
    Object.assign(env, makeFolders());
    env.lines = null;  // the running test's log
    env.hear = (text) => env.lines?.push(...text.trimEnd().split('\n').map((line) => `server: ${line}`));
    process.on('exit', () => env.server?.child.kill('SIGKILL'));  // whatever ends this process
    env.server = await startServer(env.served, env.hear);
    console.log(`serving a temporary folder at http://${HOST}:${env.server.port}/ (${process.version})`);
  },
  extend: (t, env) => {
    const lines = [];
    t.log(lines);
    env.lines = lines;
    return { env, lines, interrupted: () => env.interrupted };
  },
  // Ctrl-C / SIGTERM: the running test stops after its case; no further test starts.
  interrupt: (env) => { env.interrupted = true; },
  async teardown(env) {
    await stopServer(env.server);
    if (env.base) fs.rmSync(env.base, { recursive: true, force: true });
  },
});
