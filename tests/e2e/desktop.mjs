// Running the Skyscape desktop binary in the end-to-end tests (desktop and image): a private
// Xvfb for the suite, t.run(args) for a test (logged), and runs judged by the program's state
// at its last frame, never by how long it took.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { killChildren, privateXvfb, runProcess, startProcess, stopXvfb } from './processes.mjs';
import { executableOption, timeoutOption } from './runner.mjs';

/* The options of a suite that runs the binary: --binary FILE and --timeout SECONDS (per run). */
export const desktopOptions = () => [executableOption('binary', 'build it: cmake --build --preset native'),
  timeoutOption(600, 'each run of the binary')];

/* The suite hooks: an Xvfb display, t.run(args), and every child killed on Ctrl-C and at the end. */
export const desktopHooks = {
  async setup(options, env) {
    env.xvfb = await privateXvfb();
    env.processEnv = { ...process.env, DISPLAY: env.xvfb.display };
  },
  extend: (t, env) => {
    const { binary, out, timeout } = t.options;
    const logged = (args) => (result) => {
      t.log(`$ ${[binary, ...args].join(' ')}\nexit ${result.code}${result.timedOut ? ' (killed: timeout)' : ''}` +
        `\n--- stdout\n${result.stdout}--- stderr\n${result.stderr}`);
      return result;
    };
    return {
      /* Runs the binary in OUT on the suite's display (with `extraEnv` added to its environment); the command, exit code and output go to the test's log. */
      run: async (args, extraEnv = {}) => logged(args)(await runProcess(binary, args,
        { env: { ...env.processEnv, ...extraEnv }, cwd: out, timeoutMs: timeout * 1000 })),
      /* run() without the wait: { child, done }, `done` resolving to run()'s result once it has exited (and is logged). */
      start: (args) => {
        const started = startProcess(binary, args, { env: env.processEnv, cwd: out, timeoutMs: timeout * 1000 });
        return { child: started.child, done: started.done.then(logged(args)) };
      },
    };
  },
  // Ctrl-C / SIGTERM: the running binary is killed, so its test fails; no further test starts.
  interrupt: () => killChildren(),
  async teardown(env) {
    killChildren();
    if (env.xvfb) await stopXvfb(env.xvfb);
  },
};

export const readJson = (file) => JSON.parse(fs.readFileSync(file, 'utf8'));

/* code: a number, or 'non-zero' for a clean failure exit (a crash by a signal is never one). */
export function expectExit(result, code, what) {
  assert.ok(!result.timedOut, `${what}: still running after the timeout, killed`);
  const detail = result.stderr.trim() ? `; stderr:\n${result.stderr.trim()}` : '';
  assert.ok(typeof result.code === 'number', `${what}: ended by ${result.code} instead of exiting${detail}`);
  if (code === 'non-zero') assert.ok(result.code !== 0, `${what}: exited 0, expected a failure${detail}`);
  else assert.ok(result.code === code, `${what}: exit code ${result.code}, expected ${code}${detail}`);
}

/* One run with --frames N --stats OUT/<name>.json; resolves to the stats. */
export async function runFrames(t, name, args, frames) {
  const statsFile = path.join(t.out, `${name}.json`);
  fs.rmSync(statsFile, { force: true });
  expectExit(await t.run([...args, '--frames', String(frames), '--stats', statsFile]), 0, name);
  return readJson(statsFile);
}

/*
 * Terrain tiles are built on worker threads, at the machine's pace, so how many frames a view
 * takes to load is no constant. This runs `frames` frames, and again with twice as many (up to
 * `tries` runs) until the last frame had every wanted tile drawn; resolves to those stats (their
 * .frames is the count used).
 */
export async function runUntilLoaded(t, name, args, frames, tries = 5) {
  for (let n = frames, attempt = 1; ; n *= 2, ++attempt) {
    const s = await runFrames(t, name, args, n);
    if (s.pendingTiles === 0) return s;
    t.note(`${name}: ${s.pendingTiles} tiles still loading after ${n} frames${attempt < tries ? `, trying ${2 * n}` : ''}`);
    assert.ok(attempt < tries, `${name}: the terrain was still loading after ${n} frames`);
  }
}
