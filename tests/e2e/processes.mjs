// Child processes for the end-to-end tests: run with a time limit, and a private Xvfb display.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import { scaled } from './runner.mjs';

const FIRST_DISPLAY = 90;
const XVFB_START_MS = scaled(60000);  // a safety net: a busy machine may take a while

export const running = new Set();  // children to kill if we are interrupted

/* Kills every child still running (on Ctrl-C, or as the process ends). */
export function killChildren() {
  for (const child of running) child.kill('SIGKILL');
}

/* Runs a command to its end, or kills it after timeoutMs; resolves to { code, stdout, stderr, timedOut }. */
export function runProcess(command, args, options) {
  return startProcess(command, args, options).done;
}

/* runProcess without the wait: { child, done }, `done` resolving as runProcess does. */
export function startProcess(command, args, { env, cwd, timeoutMs }) {
  const child = spawn(command, args, { env, cwd, stdio: ['ignore', 'pipe', 'pipe'] });
  const done = new Promise((resolve) => {
    running.add(child);
    let stdout = '', stderr = '', timedOut = false;
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    const timer = setTimeout(() => { timedOut = true; child.kill('SIGKILL'); }, timeoutMs);
    const finish = (code, error) => {
      clearTimeout(timer);
      running.delete(child);
      resolve({ code, stdout, stderr: error ? `${stderr}${error.message}\n` : stderr, timedOut });
    };
    child.on('error', (error) => finish(null, error));
    child.on('close', (code, signal) => finish(code ?? signal, null));
  });
  return { child, done };
}

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/* Ends Xvfb and waits (up to 3 s, then SIGKILL) until it has removed its socket and lock file. */
export async function stopXvfb(xvfb) {
  if (xvfb.process.exitCode !== null || xvfb.process.signalCode !== null) return;
  const exited = new Promise((resolve) => xvfb.process.once('exit', resolve));
  xvfb.process.kill('SIGTERM');
  let timer;
  const late = new Promise((resolve) => { timer = setTimeout(() => resolve('late'), 3000); });
  if (await Promise.race([exited, late]) === 'late') xvfb.process.kill('SIGKILL');
  clearTimeout(timer);
}

/* Starts Xvfb on the first display from :90 up with no socket or lock file; returns { display, process }. */
export async function startXvfb() {
  for (let n = FIRST_DISPLAY; n < FIRST_DISPLAY + 20; ++n) {
    const socket = `/tmp/.X11-unix/X${n}`;
    if (fs.existsSync(socket) || fs.existsSync(`/tmp/.X${n}-lock`)) continue;
    const xvfb = spawn('Xvfb', [`:${n}`, '-screen', '0', '1280x720x24', '-nolisten', 'tcp'],
      { stdio: ['ignore', 'ignore', 'pipe'] });
    let log = '';
    xvfb.stderr.on('data', (d) => { log += d; });
    let exited = false;
    xvfb.on('exit', () => { exited = true; });
    xvfb.on('error', (error) => { exited = true; log += error.message; });
    for (const started = Date.now(); Date.now() - started < XVFB_START_MS && !exited;) {
      if (fs.existsSync(socket)) return { display: `:${n}`, process: xvfb };
      await sleep(50);
    }
    if (!exited) {
      xvfb.kill('SIGKILL');
      throw new Error(`Xvfb :${n} made no socket within ${XVFB_START_MS / 1000} s`);
    }
    // Lost a race for this display (or Xvfb is missing): say why if it is not a busy display.
    if (!/already active|lock/i.test(log)) throw new Error(`Xvfb :${n} did not start: ${log.trim()}`);
  }
  throw new Error(`no free X display in :${FIRST_DISPLAY}..:${FIRST_DISPLAY + 19}`);
}

/*
 * Xvfb for this process's tests: started now, stopped by stopXvfb() or, at the latest, when the
 * process exits (with every child still running).
 */
export async function privateXvfb() {
  const xvfb = await startXvfb();
  process.on('exit', () => {
    killChildren();
    xvfb.process.kill('SIGTERM');  // Xvfb removes its socket and lock itself
  });
  return xvfb;
}
