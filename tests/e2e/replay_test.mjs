#!/usr/bin/env node
// Recorded flights across the two targets (docs/replays.md): a flight recorded by the desktop
// binary (Xvfb) replays in the page (headless Chromium) from a link to the same state bits, half
// way and at its end; a flight flown in the page and saved with its HUD's Save flight replays on
// the desktop to the state the page ended in, and its Share flight makes a link holding the very
// recording; two minutes of flying make a link of at most 8 KB; a broken link is a warning, and
// the page flies on. Judged by the simulation's own state (its stateHash), never the wall clock.
//
//   node tests/e2e/replay_test.mjs --binary build/native/src/skyscape --dist build/web/dist [--out DIR]
//     [--timeout SECONDS] [--only desktop-to-page,...]
//
// Last line: "replay e2e: N passed, M failed".
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { runBothTargetsSuite } from './both_targets.mjs';
import { runFrames } from './desktop.mjs';
import { assertNoErrors, expectRunning, stats, waitForFrames, waitForStats } from './page.mjs';
import { REPO_ROOT, test } from './runner.mjs';

// Over the land nearest the origin (as the desktop tests fly), 30 fixed steps a frame on both
// targets (the page's ?dt= as the desktop's --dt), no HUD where no button is pressed.
const DT = 0.25;
const START = ['--pos', '-3000,500,3000', '--heading', '200'];
const SMALL = ['--width', '320', '--height', '180', '--view', '1024', '--dt', String(DT)];
// A climb, a dive into the ground at full power (a crash, and the respawn after it), a turn, a
// respawn asked for, the boost and a stall.
const FLIGHT = ['0 axis throttle 1', '0 axis pitch 0.3', '3 axis pitch -1', '10 axis pitch 0.2', '10 axis roll 0.5',
  '12 axis roll 0', '13 press R', '13.1 release R', '14 press SHIFT', '16 release SHIFT', '16 axis throttle -1',
  '16 axis pitch 1', '19 axis pitch 0'];

const timeoutMs = (t) => t.options.timeout * 1000;
const linkData = (bytes) => zlib.deflateRawSync(bytes).toString('base64url');
/* A HUD button pressed as a hand does: over it, a frame or two, then a click (where the HUD now
   has it: a frame's stats tell where the frame before drew its buttons). */
async function press(page, s, button) {
  await page.mouse.move(...s.hudButtons[button]);
  const now = await waitForFrames(page, s.frames + 2, 600000);
  await page.mouse.move(...now.hudButtons[button]);
  await waitForFrames(page, now.frames + 1, 600000);
  await page.mouse.click(...now.hudButtons[button]);
}

const replayEnded = () => {
  const s = Module.skyscapeStats();
  return s.replay && s.replay.ended ? s : null;
};

test('desktop-to-page: a flight recorded on the desktop replays in the page from a link, to the same state bits', async (t) => {
  const script = path.join(t.out, 'flight.txt');
  fs.writeFileSync(script, `${FLIGHT.join('\n')}\n`);
  const file = path.join(t.out, 'desktop.skyr');
  const flags = [...SMALL, '--hud', 'off', ...START, '--script', script];
  const half = await runFrames(t, 'desktop-half', flags, 40);  // 10 s
  const whole = await runFrames(t, 'desktop-whole', [...flags, '--record', file], 80);  // 20 s
  t.note(`desktop: at 10 s ${half.stateHash}, at 20 s ${whole.stateHash} (${fs.statSync(file).size} bytes recorded)`);

  const { page, errors } = await t.open();
  await page.goto(`${t.url}?dt=${DT}&hud=off#replay=${linkData(fs.readFileSync(file))}`);
  await expectRunning(page, timeoutMs(t));
  const halfWay = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.replay && s.replay.step >= 1200 ? s : null;
  }, null, timeoutMs(t), 'the replay did not reach 10 s');
  const end = await waitForStats(page, replayEnded, null, timeoutMs(t), 'the replay did not end');
  t.note(`page: at step ${halfWay.replay.step} ${halfWay.stateHash}, at the end ${end.stateHash} (seed ${end.seed}, ${end.terrain})`);
  assert.equal(halfWay.replay.step, 1200, 'the page stepped past 10 s in one frame');
  assert.equal(halfWay.stateHash, half.stateHash, 'the page flew the desktop\'s flight otherwise by 10 s');
  assert.equal(end.stateHash, whole.stateHash, 'the page ended the desktop\'s flight in another state');
  assert.ok(end.paused, 'the page did not pause at the end of the replay');
  assertNoErrors(errors);
});

test('page-to-desktop: a flight flown in the page and saved with Save flight replays on the desktop to the same state bits', async (t) => {
  const { page, errors } = await t.open();
  await page.goto(`${t.url}?dt=${DT}&${START[0].slice(2)}=${START[1]}&${START[2].slice(2)}=${START[3]}`);
  await expectRunning(page, timeoutMs(t));
  const told = await page.evaluate((text) => Module.skyscapeRunScript(text), `${[...FLIGHT, '20 press P'].join('\n')}\n`);
  assert.equal(told, '', `the page refused the script: ${told}`);
  const paused = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.paused && s.hudButtons && s.hudButtons.saveFlight ? s : null;
  }, null, timeoutMs(t), 'the scripted flight did not pause');
  const download = page.waitForEvent('download');
  await press(page, paused, 'saveFlight');
  const saved = await download;
  const file = path.join(t.out, 'page.skyr');
  await saved.saveAs(file);
  const after = await stats(page);
  t.note(`page: paused at ${paused.simTime} s, ${paused.stateHash}; saved ${saved.suggestedFilename()} ` +
    `(${fs.statSync(file).size} bytes, ${after.replay.recordedSteps} steps)`);
  assert.equal(after.stateHash, paused.stateHash, 'the flight moved while paused');
  assert.match(saved.suggestedFilename(), /^skyscape-flight-\d{8}-\d{6}\.skyr$/);
  // Share flight: a link holding the same recording.
  await press(page, after, 'shareFlight');
  const link = await page.waitForFunction(() => window.skyscapeFlightLink, null, { timeout: timeoutMs(t) }).then((h) => h.jsonValue());
  const unpacked = zlib.inflateRawSync(Buffer.from(new URL(link).hash.replace(/^#replay=/, ''), 'base64url'));
  t.note(`Share flight: a link of ${link.length} characters`);
  assert.ok(unpacked.equals(fs.readFileSync(file)), 'the shared link does not hold the saved recording');
  assertNoErrors(errors);

  const frames = Math.ceil(after.replay.recordedSteps / (DT * 120)) + 4;
  const replayed = await runFrames(t, 'desktop-replay', [...SMALL, '--hud', 'off', '--replay', file], frames);
  t.note(`desktop: ${replayed.stateHash} after ${replayed.simTime} s (${JSON.stringify(replayed.replay)})`);
  assert.ok(replayed.replay.ended, 'the desktop did not reach the end of the page\'s flight');
  assert.equal(replayed.stateHash, paused.stateHash, 'the desktop ended the page\'s flight in another state');
});

test('share-link: two minutes of flying make a link of at most 8 KB; a broken link is a warning and the page flies on', async (t) => {
  // Two minutes with a change of the controls every second (the keys of a person flying),
  // recorded on the desktop and packed as the page's Share flight packs it (deflate, base64url:
  // the same recording, as page-to-desktop shows).
  const lines = [];
  for (let s = 0; s < 120; ++s) {
    lines.push(`${s} axis roll ${((s * 37) % 11 - 5) / 10}`, `${s} axis pitch ${((s * 13) % 7 - 3) / 10}`);
    if (s % 10 === 0) lines.push(`${s} axis throttle ${(s % 20) / 20 + 0.5}`);
  }
  const script = path.join(t.out, 'two-minutes.txt');
  fs.writeFileSync(script, `${lines.join('\n')}\n`);
  const file = path.join(t.out, 'two-minutes.skyr');
  const flown = await runFrames(t, 'two-minutes', [...SMALL, '--hud', 'off', ...START, '--script', script, '--record', file], 120 / DT);
  const bytes = fs.readFileSync(file);
  const link = `${t.url}#replay=${linkData(bytes)}`;
  t.note(`two minutes (${flown.replay.recordedSteps} steps): ${bytes.length} bytes recorded, a link of ${link.length} characters`);
  assert.equal(flown.replay.recordedSteps, 120 * 120);
  assert.ok(link.length <= 8192, `two minutes of flying took a link of ${link.length} characters`);

  const { page, errors } = await t.open();
  await page.goto(`${t.url}?dt=${DT}#replay=not!a*flight`);
  await expectRunning(page, timeoutMs(t));
  const warning = await page.locator('#warning').innerText();
  t.note(`broken link: ${warning.split('\n')[0]}`);
  assert.match(warning, /The link's flight could not be read/);
  const s = await stats(page);
  assert.ok(!s.replay.playing && s.frames > 0, 'a broken link started a replay, or the page stopped');
  assertNoErrors(errors);
});

// ---- Runner ---------------------------------------------------------------------------------------

runBothTargetsSuite({ suite: 'replay', script: 'replay_test', defaultOut: path.join(REPO_ROOT, 'build', 'replay-e2e') });
