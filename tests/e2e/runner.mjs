// The runner every end-to-end script shares: declarative command-line options, a registry of
// tests, one result line per test with its notes, a log file per test, and the closing line
// that ./skyscape.sh counts, "<suite> e2e: N passed, M failed" (exit 1 if M > 0).
//
//   import { runSuite, test, timeoutOption } from './runner.mjs';
//   test('a. the page loads', async (t) => { t.note('...'); assert.ok(...); });
//   runSuite({ suite: 'page', script: 'page_test', options: [{ name: 'dist', kind: 'path', required: true }],
//              setup: async (options) => env, extend: (t, env) => ({ ... }), teardown: async (env) => {} });
//
// Tests judge simulated time and frame counts, never the wall clock: timeouts are only a safety
// net against a hang. Every default timeout is multiplied by SKYSCAPE_E2E_TIMEOUT_SCALE (a number
// > 0, default 1), for a slow or busy machine.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

export const TIMEOUT_SCALE = (() => {
  const text = process.env.SKYSCAPE_E2E_TIMEOUT_SCALE;
  const scale = text === undefined || text === '' ? 1 : Number(text);
  if (scale > 0 && Number.isFinite(scale)) return scale;
  console.error(`SKYSCAPE_E2E_TIMEOUT_SCALE=${text} is not a number > 0: timeouts are not scaled`);
  return 1;
})();

/* A safety-net timeout in ms, scaled for slow machines. */
export const scaled = (ms) => ms * TIMEOUT_SCALE;

// ---- Options ------------------------------------------------------------------------------------
//
// An option: { name, kind, value, default, required, check, message }.
//   name      the flag without "--" ("out"); the parsed value's key is its camelCase ("out")
//   kind      'path' (resolved against the working folder), 'number', 'string' or 'list'
//             (comma-separated, trimmed)
//   value     what the usage line shows for the value (default: the kind in capitals)
//   default   the value when the flag is absent (a path default is resolved too)
//   required  the flag must be given
//   check     (value, options) => true if the value is acceptable; checked after every flag is read
//   message   what is wrong when check fails: text, or (value, options) => text

const camelCase = (name) => name.replace(/-([a-z])/g, (_, c) => c.toUpperCase());
const flagUsage = (spec) => `--${spec.name} ${spec.value ?? spec.kind.toUpperCase()}`;

/* The usage line of a script with these options. */
export function usageLine(script, specs) {
  const flags = specs.map((spec) => (spec.required ? flagUsage(spec) : `[${flagUsage(spec)}]`));
  return `usage: node tests/e2e/${script}.mjs ${flags.join(' ')}`;
}

function convert(spec, text) {
  switch (spec.kind) {
    case 'path': return path.resolve(text);
    case 'number': {
      const n = text.trim() === '' ? NaN : Number(text);
      if (!Number.isFinite(n)) throw new Error(`--${spec.name} expects a number, not "${text}"`);
      return n;
    }
    case 'list': return text.split(',').map((item) => item.trim()).filter((item) => item !== '');
    case 'string': return text;
    default: throw new Error(`option --${spec.name} has an unknown kind "${spec.kind}"`);
  }
}

/* argv (without node and the script) into { key: value }; throws an Error that says what is wrong. */
export function parseOptions(argv, specs) {
  const options = {};
  for (const spec of specs) {
    const key = camelCase(spec.name);
    options[key] = spec.default === undefined ? null : spec.kind === 'path' ? path.resolve(spec.default) : spec.default;
  }
  const given = new Set();
  for (let i = 0; i < argv.length; ++i) {
    const spec = specs.find((s) => argv[i] === `--${s.name}`);
    if (!spec) throw new Error(`unknown argument "${argv[i]}"`);
    if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`);
    options[camelCase(spec.name)] = convert(spec, argv[++i]);
    given.add(spec.name);
  }
  for (const spec of specs) {
    if (spec.required && !given.has(spec.name)) throw new Error(`${flagUsage(spec)} is required`);
  }
  for (const spec of specs) {
    const value = options[camelCase(spec.name)];
    if (value === null || !spec.check || spec.check(value, options)) continue;
    const message = typeof spec.message === 'function' ? spec.message(value, options) : spec.message;
    throw new Error(message ?? `--${spec.name}: invalid value "${value}"`);
  }
  return options;
}

/* --timeout SECONDS for the waits of a script: `seconds` (scaled) by default. */
export const timeoutOption = (seconds, what = 'each wait') => ({
  name: 'timeout', kind: 'number', value: 'SECONDS', default: seconds * TIMEOUT_SCALE,
  check: (v) => v > 0, message: `--timeout expects seconds > 0 (${what}; default ${seconds} x SKYSCAPE_E2E_TIMEOUT_SCALE)`,
});

/* A folder option that must hold these files. */
export const folderWith = (name, files, defaultValue) => ({
  name, kind: 'path', value: 'DIR', default: defaultValue, required: defaultValue === undefined,
  check: (dir) => files.every((file) => fs.existsSync(path.join(dir, file))),
  message: (dir) => `${dir} has no ${files.find((file) => !fs.existsSync(path.join(dir, file)))}`,
});

/* An executable file option (the desktop binary). */
export const executableOption = (name, hint) => ({
  name, kind: 'path', value: 'FILE', required: true,
  check: (file) => {
    try {
      fs.accessSync(file, fs.constants.X_OK);
      return fs.statSync(file).isFile();
    } catch {
      return false;
    }
  },
  message: (file) => `${file} is not an executable file${hint ? ` (${hint})` : ''}`,
});

// ---- A program: options, signals, exit code ------------------------------------------------------

/*
 * Parses the options (on an error: the message and the usage line on stderr, failed() and exit
 * 2), then runs main(options, signal). signal.interrupted names a SIGINT / SIGTERM received, after
 * which onInterrupt() has run; main resolves to the exit code (130 after a signal).
 */
export async function runProgram({ script, options: specs, main, onInterrupt = () => {}, failed = () => {} }) {
  let options;
  try {
    options = parseOptions(process.argv.slice(2), specs);
  } catch (e) {
    console.error(`${script}: ${e.message}\n${usageLine(script, specs)}`);
    failed();
    process.exit(2);
  }
  const signal = { interrupted: null };
  for (const name of ['SIGINT', 'SIGTERM']) {
    process.once(name, () => {
      signal.interrupted = name;
      onInterrupt();
    });
  }
  const code = await main(options, signal);
  process.exit(signal.interrupted ? 130 : code);
}

// ---- Tests ----------------------------------------------------------------------------------------

const tests = [];

/* Registers a test. Its name starts with an id that says what it judges ("overview: ..."), which
   --only selects. */
export function test(name, fn) {
  if (!/^[a-z0-9-]+: /.test(name)) throw new Error(`a test's name starts with its id and a colon: "${name}"`);
  tests.push({ name, fn });
}

/* The id --only matches: the name up to its colon. */
export const testId = (name) => name.split(':')[0].trim();
/* A file-name part for the test: its name in lower-case words (several tests may share an id). */
const slug = (name) => name.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');

class Skip extends Error {}

function withTimeout(promise, ms, what) {
  if (!ms) return promise;
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} timed out after ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

/* An error as lines for the report: Playwright's call log and colours left out. */
const describe = (error) => String(error?.message || error).split('Call log:')[0].replace(/\x1b\[[0-9;]*m/g, '').trim();

/*
 * Runs one test: resolves to 'passed', 'failed' or 'skipped'. The test gets t with
 *   t.out            the output folder (--out)
 *   t.options        every parsed option
 *   t.note(text)     a line printed under the test's result
 *   t.log(entry)     a block for the test's log file (text, or an array of lines still being
 *                    filled in: it is read when the test ends)
 *   t.cleanup(fn)    runs (awaited) when the test ends, passed or not
 *   t.skip(reason)   ends the test as skipped
 * and whatever extend(t) adds.
 */
async function runTest(entry, config, options, env) {
  const notes = [], logs = [], cleanups = [];
  const t = {
    out: options.out,
    options,
    note: (text) => notes.push(text),
    log: (block) => logs.push(block),
    cleanup: (fn) => cleanups.push(fn),
    skip: (reason) => { throw new Skip(reason); },
  };
  Object.assign(t, config.extend?.(t, env));
  const started = Date.now();
  let failure = null;
  try {
    await withTimeout(entry.fn(t), config.testTimeoutMs?.(options), entry.name);
  } catch (e) {
    failure = e;
  }
  for (const fn of cleanups.reverse()) await Promise.resolve().then(fn).catch(() => {});
  if (logs.length > 0 && config.logPrefix) {
    const text = logs.map((block) => (Array.isArray(block) ? block.join('\n') : block)).join('\n----\n');
    fs.writeFileSync(path.join(options.out, `${config.logPrefix}-${slug(entry.name)}.txt`), text + '\n');
  }

  const seconds = ((Date.now() - started) / 1000).toFixed(1);
  const skipped = failure instanceof Skip;
  const status = skipped ? 'skip' : failure ? 'FAIL' : 'ok  ';
  console.log(`${status} ${entry.name} (${seconds} s)${skipped ? `: ${failure.message}` : ''}`);
  for (const note of notes) console.log(`       ${note}`);
  if (failure && !skipped) console.log(`       ${describe(failure).split('\n').join('\n       ')}`);
  return skipped ? 'skipped' : failure ? 'failed' : 'passed';
}

/*
 * Runs the registered tests in order and ends the process with the closing line.
 *   suite        the closing line's first word: "<suite> e2e: N passed, M failed"
 *   script       the script's name without .mjs, for messages and the usage line
 *   options      its options; --out (default defaultOut) and --only are added
 *   setup        async (options) => env, once before the tests (a failure counts as one)
 *   extend       (t, env) => object merged into each test's t
 *   teardown     async (env), once after the tests, also after a failed setup (env may be partial)
 *   interrupt    (env) on SIGINT / SIGTERM: end what is running; no further test starts
 *   testTimeoutMs (options) => ms for the whole of one test (none if absent)
 *   logPrefix    each test's log goes to OUT/<logPrefix>-<id>.txt
 */
export function runSuite(config) {
  const specs = [...config.options,
    { name: 'out', kind: 'path', value: 'DIR', default: config.defaultOut },
    { name: 'only', kind: 'list', value: 'ID,...' }];
  const env = {};
  const closing = (passed, failed) => console.log(`${config.suite} e2e: ${passed} passed, ${failed} failed`);
  return runProgram({
    script: config.script,
    options: specs,
    failed: () => closing(0, 1),
    onInterrupt: () => config.interrupt?.(env),
    main: async (options, signal) => {
      fs.mkdirSync(options.out, { recursive: true });
      const unknown = (options.only ?? []).filter((id) => !tests.some((entry) => testId(entry.name) === id));
      if (unknown.length > 0) {
        console.log(`FAIL --only: no test ${unknown.join(', ')} (the tests are ${[...new Set(tests.map((e) => testId(e.name)))].join(', ')})`);
        closing(0, 1);
        return 2;
      }
      let passed = 0, failed = 0;
      const skipped = [];
      try {
        Object.assign(env, await config.setup?.(options, env));
        for (const entry of tests) {
          if (signal.interrupted) break;
          if (options.only && !options.only.includes(testId(entry.name))) continue;
          const result = await runTest(entry, config, options, env);
          if (result === 'passed') ++passed;
          else if (result === 'failed') ++failed;
          else skipped.push(testId(entry.name));
        }
      } catch (e) {
        console.log(`FAIL setting up: ${describe(e)}`);
        ++failed;
      } finally {
        await config.teardown?.(env);
      }
      if (signal.interrupted) console.log(`stopped by ${signal.interrupted}`);
      if (skipped.length > 0) console.log(`${config.suite} e2e: skipped ${skipped.join(', ')}`);
      closing(passed, failed);
      return failed > 0 ? 1 : 0;
    },
  });
}
