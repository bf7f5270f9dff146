#!/usr/bin/env node
// End-to-end test of the Skyscape desktop binary under Xvfb (Mesa llvmpipe: real GL, in software).
//
//   node tests/e2e/desktop_test.mjs --binary build/native/src/skyscape [--out DIR] [--timeout SECONDS] [--only scene,heightmap,...]
//
// Starts its own Xvfb on the first free display from :90 up, runs the binary once or more per
// test with --frames/--dt (fixed simulated time, so every run is repeatable), checks its exit
// code, stderr, --stats JSON and --screenshot PNG, and ends with one line:
// "desktop e2e: N passed, M failed" (exit 1 if M > 0). Every run of the binary is killed after
// --timeout seconds (default 600 x SKYSCAPE_E2E_TIMEOUT_SCALE: a safety net, nothing is judged by
// the clock). OUT (default build/native/e2e) receives desktop.png, the stats files and one log per
// test (command lines, exit codes, stdout and stderr).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { desktopHooks, desktopOptions, expectExit, readJson, runFrames, runUntilLoaded } from './desktop.mjs';
import { bandDifferences, colourDistance, decodeGreyPng16, decodePng, luminance, meanColour, show, skyBelowSkyline } from './image.mjs';
import { sleep } from './processes.mjs';
import { REPO_ROOT, runSuite, test } from './runner.mjs';

const DATA = path.join(REPO_ROOT, 'tests', 'e2e', 'data');
// Software GL is slow: small windows and a short view distance keep each run to seconds.
const SMALL = ['--width', '320', '--height', '180', '--view', '1024'];
// The default world (continents, seed 1) has sea around the origin; the tests that need ground
// fly from LAND (the land nearest the origin), on a plain that rises gently to 275 m over 9 km
// towards heading 200. (A flight without --pos starts further west, where heading 0 looks at land.)
const LAND = { x: -3000, ground: 41.1, z: 3000, heading: 200 };
const overLand = (height) => [LAND.x, height, LAND.z];

// ---- Helpers for the tests -----------------------------------------------------------------

const firstLine = (text) => text.split('\n')[0];

/* The flight stats of a scripted run with a fixed start, read back from --stats. */
async function fly(t, name, { frames, dt, start, heading, script, flight, extra = [] }) {
  const args = [...SMALL, '--dt', String(dt), '--pos', start.join(','), '--heading', String(heading), ...extra];
  if (script) args.push('--script', path.join(DATA, script));
  if (flight) args.push('--flight', flight);
  return runFrames(t, name, args, frames);
}

const showStats = (s) => `pos (${s.position.map((v) => v.toFixed(1)).join(', ')}), speed ${s.speed.toFixed(1)} m/s, ` +
  `ground ${s.groundHeight.toFixed(1)} m, crashed ${s.crashed}, t ${s.simTime.toFixed(2)} s`;

// ---- Tests -------------------------------------------------------------------------------------

test('scene: renders sky, ground and HUD and reports its stats', async (t) => {
  const png = path.join(t.out, 'desktop.png');
  fs.rmSync(png, { force: true });
  // The picture is judged once the view's terrain is in (40 frames, or more where it is not yet).
  const s = await runUntilLoaded(t, 'desktop', ['--width', '480', '--height', '270', '--view', '1280', '--dt', '0.02',
    '--screenshot', png], 40);
  t.note(`renderer "${s.renderer}", ${s.tiles} tiles (${s.pendingTiles} pending) after ${s.frames} frames, ` +
    `${s.drawCalls} draws, ${s.triangles} triangles, mean frame ${s.meanFrameMs.toFixed(1)} ms`);
  assert.ok(s.frames >= 40 && s.frames % 40 === 0, `${s.frames} frames drawn, asked for a multiple of 40`);
  assert.ok(typeof s.renderer === 'string' && s.renderer.length > 0, 'renderer is empty');
  assert.ok(s.tiles > 0 && s.drawCalls > 0 && s.triangles > 0,
    `nothing drawn: ${s.tiles} tiles, ${s.drawCalls} draws, ${s.triangles} triangles`);
  assert.equal(s.width, 480);
  assert.equal(s.height, 270);

  const image = decodePng(fs.readFileSync(png));
  assert.equal(`${image.width}x${image.height}`, '480x270', 'screenshot size');
  // The HUD window covers about x 10..370, y 10..230 px at this size: sky is sampled right of it,
  // ground below it, and the HUD itself just inside its top-left corner.
  const sky = meanColour(image, { x0: 0.8, y0: 0.01, x1: 0.98, y1: 0.08 });
  const ground = meanColour(image, { x0: 0.2, y0: 0.87, x1: 0.8, y1: 0.98 });
  const hud = meanColour(image, { x0: 12 / 480, y0: 12 / 270, x1: 60 / 480, y1: 40 / 270 });
  t.note(`sky ${show(sky)}, ground ${show(ground)}, HUD ${show(hud)}`);
  assert.ok(sky.b > sky.r && sky.b > 120, `top rows are not sky-blue: ${show(sky)}`);
  assert.ok(colourDistance(ground, sky) > 40, `the lower area looks like sky: ${show(ground)} vs ${show(sky)}`);
  assert.ok(colourDistance(hud, sky) > 40 && luminance(hud) < luminance(sky),
    `no dark HUD window at the top left: ${show(hud)} vs sky ${show(sky)}`);
});

test('thrust: holding W speeds the plane up along its heading, in both flight models', async (t) => {
  // Over the sea around the origin (the default world, seed 1): nothing to hit at 400 m.
  // classic (the original design's thrust against drag) reacts at once; aero's W moves a throttle
  // lever that stays where it is left (at 0.5 a second), so its flight is longer.
  for (const [model, frames] of [['classic', 50], ['aero', 120]]) {
    const flight = { frames, dt: 0.05, start: [0, 400, 0], heading: 0, flight: model };
    const coasting = await fly(t, `coast-${model}`, flight);
    const thrust = await fly(t, `hold-w-${model}`, { ...flight, script: 'hold_w.txt' });
    t.note(`${model}, without W: ${showStats(coasting)}`);
    t.note(`${model}, with W:    ${showStats(thrust)}`);
    assert.equal(thrust.flight, model);
    for (const s of [coasting, thrust]) {
      assert.ok(!s.crashed && s.groundHeight < 300, `the start was not clear of the ground: ${showStats(s)}`);
    }
    assert.ok(thrust.speed > coasting.speed + 5,
      `${model}: W did not speed the plane up: ${thrust.speed.toFixed(1)} vs ${coasting.speed.toFixed(1)} m/s`);
    // Heading 0 faces +x: the flight must go that way, further with thrust than without.
    const [dx, dy, dz] = thrust.position.map((v, i) => v - flight.start[i]);
    assert.ok(dx >= 50, `${model}: moved only ${dx.toFixed(1)} m along +x`);
    assert.ok(Math.abs(dz) < 0.1 * dx && Math.abs(dy) < 0.1 * dx,
      `${model}: the displacement (${dx.toFixed(1)}, ${dy.toFixed(1)}, ${dz.toFixed(1)}) is not along +x`);
    assert.ok(thrust.position[0] > coasting.position[0] + 10, `${model}: with W the plane got no further than without`);
  }
});

test('dive-crash: a dive into the ground crashes and stops on the surface', async (t) => {
  // In the default (aero) model: two seconds of full nose-down stick from 150 m above the land
  // bring the nose to about 48 degrees down, which the assist then holds; the impact comes at
  // about 4.1 s, the respawn 2 s later, so at 5 s the plane lies crashed where it hit. The land
  // there is wooded: without the trees, so the ground is what it hits.
  const s = await fly(t, 'dive', { frames: 100, dt: 0.05, start: overLand(LAND.ground + 150), heading: LAND.heading,
    script: 'dive.txt', extra: ['--trees', 'off'] });
  assert.equal(s.flight, 'aero', 'the dive is not flown in the default model');
  t.note(showStats(s));
  assert.equal(s.crashed, true, `no crash: ${showStats(s)}`);
  assert.ok(s.position[1] >= s.groundHeight - 0.01,
    `the plane is below the surface: y ${s.position[1]} vs ground ${s.groundHeight}`);
  assert.ok(s.position[1] <= s.groundHeight + 1, `the crashed plane hangs ${(s.position[1] - s.groundHeight).toFixed(2)} m above the surface`);
  assert.ok(s.groundHeight > 0, `the plane came down on the sea, not on the land: ${showStats(s)}`);
  assert.equal(s.crashCause, 'terrain');
});

test('bad-flag: a bad flag exits 2 naming the flag, with the usage', async (t) => {
  for (const [args, flag] of [[['--bogus'], '--bogus'], [['--seed', 'abc'], '--seed']]) {
    const result = await t.run(args);
    t.note(`${args.join(' ')}: exit ${result.code}, "${firstLine(result.stderr)}"`);
    expectExit(result, 2, args.join(' '));
    const lines = result.stderr.split('\n');
    assert.ok(lines[0].includes(flag), `stderr's first line does not name ${flag}: "${lines[0]}"`);
    assert.match(lines[1] ?? '', /^usage:/, `no usage after the error: "${lines[1]}"`);
  }
});

test('bad-shader: a broken shader fails with the driver log and its line number', async (t) => {
  const dir = path.join(t.out, 'broken-shaders');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir);
  const shaders = path.join(REPO_ROOT, 'shaders');
  for (const name of fs.readdirSync(shaders).filter((n) => /\.(vert|frag|glsl)$/.test(n))) {
    fs.copyFileSync(path.join(shaders, name), path.join(dir, name));
  }
  const frag = path.join(dir, 'terrain.frag');
  const lines = fs.readFileSync(frag, 'utf8').split('\n');
  assert.ok(lines.length >= 20, 'terrain.frag has fewer than 20 lines');
  lines[19] = 'this is not glsl;';  // line 20
  fs.writeFileSync(frag, lines.join('\n'));

  const result = await t.run(['--shader-dir', dir, '--frames', '2', '--width', '64', '--height', '64']);
  t.note(`exit ${result.code}: ${result.stderr.trim().split('\n').join(' | ')}`);
  expectExit(result, 'non-zero', 'broken shader');
  assert.match(result.stderr, /terrain\.frag/, 'stderr does not name terrain.frag');
  assert.match(result.stderr, /\b0:20\b|\(20\)/, 'the compile log does not point at line 20');
});

test('bad-script: a missing or malformed script is reported with its file and line', async (t) => {
  const missing = '/nonexistent/skyscape-script.txt';
  const gone = await t.run(['--script', missing, '--frames', '2']);
  t.note(`missing: exit ${gone.code}, "${firstLine(gone.stderr)}"`);
  expectExit(gone, 2, 'missing script');
  assert.ok(gone.stderr.includes(missing), 'stderr does not name the missing file');

  const bad = await t.run(['--script', path.join(DATA, 'malformed.txt'), '--frames', '2']);
  t.note(`malformed: exit ${bad.code}, "${firstLine(bad.stderr)}"`);
  expectExit(bad, 2, 'malformed script');
  assert.match(bad.stderr, /malformed\.txt/, 'stderr does not name the script');
  assert.match(bad.stderr, /line 2\b/, 'stderr does not name line 2');
});

test('tiny-window: the smallest window (64x64) renders and exits cleanly', async (t) => {
  const png = path.join(t.out, 'small.png');
  fs.rmSync(png, { force: true });
  const s = await runFrames(t, 'small', ['--width', '64', '--height', '64', '--view', '1024', '--dt', '0.05',
    '--screenshot', png], 5);
  assert.deepEqual([s.frames, s.width, s.height], [5, 64, 64], 'stats frames, width, height');
  const image = decodePng(fs.readFileSync(png));
  assert.equal(`${image.width}x${image.height}`, '64x64', 'screenshot size');
});

// Camera-relative rendering: 1e8 m out nothing jitters. A still scene renders the same
// frame twice, and in steady flight the aircraft stays on the same pixels frame after frame
// and sits where it sits near the origin.
test('far-out: 1e8 m from the origin: still frames identical, the aircraft steady to a pixel', async (t) => {
  // 1000 m up: the default world's ground there is 478 m, the sea near the origin; the chase
  // camera then sits the same above the plane in both places.
  const far = '100000000,1000,100000000';
  const view = ['--width', '480', '--height', '270', '--view', '1024', '--hud', 'off', '--msaa', 'off'];
  const shot = async (name, args) => {
    const png = path.join(t.out, `${name}.png`);
    fs.rmSync(png, { force: true });
    expectExit(await t.run([...view, ...args, '--screenshot', png]), 0, name);
    return decodePng(fs.readFileSync(png));
  };
  // Frames N and N + 1 of a paused scene, once its terrain is in: from N = 40, doubled while a
  // tile was still loading in either (workers build tiles at the machine's pace).
  const still = [...view, '--pos', far, '--heading', '30', '--paused', 'on'];
  const stillShot = async (name, frames) => {
    const png = path.join(t.out, `${name}.png`);
    fs.rmSync(png, { force: true });
    const s = await runFrames(t, name, [...still, '--screenshot', png], frames);
    return { s, image: decodePng(fs.readFileSync(png)) };
  };
  let a, b;
  for (let n = 40; ; n *= 2) {
    [a, b] = [await stillShot('far-still-a', n), await stillShot('far-still-b', n + 1)];
    if (a.s.pendingTiles === 0 && b.s.pendingTiles === 0) break;
    t.note(`still scene: tiles still loading after ${n} / ${n + 1} frames (${a.s.pendingTiles} / ${b.s.pendingTiles})`);
    assert.ok(n < 640, `the still scene's terrain was still loading after ${n + 1} frames`);
  }
  let differing = 0;
  for (let i = 0; i < a.image.pixels.length; ++i) differing += a.image.pixels[i] !== b.image.pixels[i];
  t.note(`still scene: ${differing} bytes differ between frames ${a.s.frames} and ${b.s.frames}`);
  assert.equal(differing, 0, 'a still scene 1e8 m out changes from frame to frame');

  // Steady level flight: the throttle that holds cruise speed (drag balances thrust).
  const script = path.join(t.out, 'steady.txt');
  fs.writeFileSync(script, '0.0 axis throttle 0.4166667\n');
  const flying = (pos, frames) => ['--pos', pos, '--heading', '30', '--dt', String(1 / 60), '--script', script,
    '--frames', String(frames)];
  const plane = (image) => {  // centroid of the aircraft's orange-red trim
    let n = 0, sx = 0, sy = 0;
    for (let y = 0; y < image.height; ++y) {
      for (let x = 0; x < image.width; ++x) {
        const i = (y * image.width + x) * image.channels;
        const [r, g, bl] = [image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]];
        if (r > 170 && g < 130 && bl < 90 && r > g + 70) { ++n; sx += x; sy += y; }
      }
    }
    assert.ok(n >= 8, `the aircraft's trim is not in the picture (${n} pixels)`);
    return { x: sx / n, y: sy / n, n };
  };
  const p40 = plane(await shot('far-fly-40', flying(far, 40)));
  const p41 = plane(await shot('far-fly-41', flying(far, 41)));
  const home = plane(await shot('near-fly-40', flying('0,1000,0', 40)));
  const fmt = (p) => `(${p.x.toFixed(2)}, ${p.y.toFixed(2)}) from ${p.n} px`;
  t.note(`aircraft at 1e8 m: frame 40 ${fmt(p40)}, frame 41 ${fmt(p41)}; near the origin ${fmt(home)}`);
  assert.ok(Math.hypot(p41.x - p40.x, p41.y - p40.y) <= 1, 'the aircraft moved on screen between frames');
  assert.ok(Math.hypot(home.x - p40.x, home.y - p40.y) <= 1, 'the aircraft sits elsewhere 1e8 m out');
});

// Streaming keeps up: straight ahead at full boost (240 m/s) for 600 frames of 1/30 s, tiles are
// built on worker threads, never on the main thread, and no hole opens on the ground track ahead
// (counted from the frame the first view had loaded, which must come early: else few frames are
// judged). The main thread's time on terrain is a wall-clock figure (a busy machine stretches
// it): it is shown, not judged. Flown in the classic model (the original design's), whose boost
// is at full speed within seconds; aero's takes far longer to get there.
test('boost-streaming: a straight flight at full boost never waits for terrain or shows a hole', async (t) => {
  const script = path.join(t.out, 'boost.txt');
  fs.writeFileSync(script, '0.0 press SHIFT\n');
  // In the classic world: at 1/30 s simulated a frame and about 1 ms drawn, this flight runs at
  // some 30x real time, and the continents' level-0 tiles cost 12x classic's to build, so no
  // worker keeps up with them at that pace (in real time it needs some 30 level-0 tiles a second,
  // about 25 ms of a worker's second, by the bench's 760 ns a vertex). Classic's cheap tiles
  // keep this a test of the streaming's logistics; test lod-boost flies the default world at full boost.
  const s = await runFrames(t, 'boost', ['--terrain', 'classic', '--width', '160', '--height', '90', '--view', '1024',
    '--hud', 'off', '--flight', 'classic', '--pos', '0,400,0', '--heading', '20', '--dt', String(1 / 30), '--script', script], 600);
  const travelled = Math.hypot(s.position[0], s.position[2]);
  t.note(`${travelled.toFixed(0)} m in ${s.simTime.toFixed(1)} s at up to ${s.speed.toFixed(0)} m/s; loaded at frame ` +
         `${s.loadedFrame}; ${s.holeFrames} frames with a hole ahead; ${s.workers} worker threads; ` +
         `worst main-thread terrain time ${s.worstTerrainMs.toFixed(2)} ms a frame (wall clock, not judged)`);
  assert.equal(s.frames, 600);
  assert.ok(s.speed > 200 && travelled > 3000, 'the boost did not reach full speed');
  assert.equal(s.crashed, false, 'crashed on the way');
  assert.ok(s.workers >= 1, 'no worker threads: the main thread builds the tiles itself');
  assert.ok(s.loadedFrame > 0 && s.loadedFrame <= 100, `the first view loaded at frame ${s.loadedFrame}, not by 100`);
  assert.equal(s.holeFrames, 0, 'the terrain ahead was missing in some frames');
});

// Outputs that cannot be written are errors, never "written": a full device, a missing folder.
test('unwritable: a screenshot, stats file or frame folder that cannot be written exits 1 and says which', async (t) => {
  const base = ['--width', '64', '--height', '64', '--view', '1024', '--dt', '0.05', '--frames', '2'];
  for (const [flag, target] of [['--stats', '/dev/full'], ['--screenshot', '/dev/full'],
    ['--stats', path.join(t.out, 'no-such-folder', 's.json')], ['--screenshot-dir', path.join(t.out, 'no-such-folder')]]) {
    const result = await t.run([...base, flag, target]);
    t.note(`${flag} ${target}: exit ${result.code}, "${result.stderr.trim().split('\n').join(' | ')}"`);
    expectExit(result, 1, `${flag} ${target}`);
    assert.ok(result.stderr.includes(target), `stderr does not name ${target}`);
    assert.ok(!/written/.test(result.stdout), `stdout claims it was written: "${result.stdout.trim()}"`);
  }
  // A 100 kB path (an argument can hold 128 kB) is said once, cut to what a system could open
  // (once it was printed whole, twice).
  const long = path.join(t.out, `${'x'.repeat(100000)}.png`);
  const result = await t.run([...base, '--screenshot', long]);
  expectExit(result, 1, 'a 100 kB screenshot path');
  t.note(`a 100 kB path: ${result.stderr.length} bytes of stderr`);
  assert.ok(result.stderr.length < 6000, `${result.stderr.length} bytes of stderr for a 100 kB path`);
  assert.match(result.stderr, /\(100\d{3} bytes\)/, 'the message does not say how long the path was');
});

test('script-folder: a folder given as the script is a usage error', async (t) => {
  const result = await t.run(['--script', DATA, '--frames', '2']);
  t.note(`exit ${result.code}, "${firstLine(result.stderr)}"`);
  expectExit(result, 2, 'a folder as --script');
  assert.ok(result.stderr.includes(DATA), 'stderr does not name the folder');
});

// --dt is simulated in full (a long step is split into fixed steps, never capped), and the same
// script with the same flags gives the same flight bit for bit.
test('fixed-dt: --dt 1 simulates a second a frame, and a scripted run repeats exactly', async (t) => {
  const long = await runFrames(t, 'dt-one', [...SMALL, '--hud', 'off', '--pos', '0,900,0', '--dt', '1'], 8);
  t.note(`--frames 8 --dt 1: simTime ${long.simTime} s`);
  assert.equal(long.simTime, 8);
  const script = path.join(t.out, 'repeat.txt');
  fs.writeFileSync(script, '0 press W\n0.4 axis roll 0.5\n1.4 axis roll 0\n1.5 press SHIFT\n');
  const args = [...SMALL, '--hud', 'off', '--pos', '0,900,0', '--heading', '30', '--dt', '0.05', '--script', script];
  const a = await runFrames(t, 'repeat-a', args, 60);
  const b = await runFrames(t, 'repeat-b', args, 60);
  const flight = (s) => ({ position: s.position, speed: s.speed, headingDeg: s.headingDeg, rollDeg: s.rollDeg,
    pitchDeg: s.pitchDeg, simTime: s.simTime });
  t.note(`twice: ${JSON.stringify(flight(a))}`);
  assert.deepEqual(flight(b), flight(a), 'the same scripted run flew differently');
  // Hands off, the default (aero) model cruises at 50 m/s on heading 30: the bank turned it, the
  // boost sped it up.
  assert.ok(a.speed > 56 && Math.abs(a.headingDeg - 30) > 5, 'the script did not take effect');
});

// A script's set lines change what the settings panel would, at their simulated time: a new
// world (the seed, then the original terrain, whose trees auto turns off), the air and the hour;
// a bad one is an error naming its line.
test('script-set: a script\'s set lines switch the world, the air and the time mid-flight', async (t) => {
  const script = path.join(t.out, 'set.txt');
  fs.writeFileSync(script, '0.5 set seed 7\n0.5 set air fog\n1.0 set time 6\n1.0 set terrain classic\n1.5 set view 2048\n');
  const args = [...SMALL, '--hud', 'off', '--pos', '0,900,0', '--dt', '0.05', '--script', script];
  const before = await runFrames(t, 'set-before', args, 8);  // 0.4 s: none of them yet
  const after = await runFrames(t, 'set-after', args, 40);
  const shown = (s) => `seed ${s.seed}, ${s.terrain}, air ${s.air}, ${s.timeOfDay} h, trees ${s.trees}, ${s.tiles} tiles`;
  t.note(`at 0.4 s: ${shown(before)}; at 2 s: ${shown(after)}`);
  assert.deepEqual([before.seed, before.terrain, before.air, before.timeOfDay], [1, 'continents', 'scattering', 15.5]);
  assert.deepEqual([after.seed, after.terrain, after.air, after.timeOfDay], [7, 'classic', 'fog', 6]);
  assert.equal(after.trees, 'off', 'the original terrain kept its trees');
  assert.ok(after.tiles > 0 && !after.crashed, 'the new world has no ground');
  fs.writeFileSync(script, '0 set seed 7\n1 set frames 3\n');
  const bad = await t.run([...SMALL, '--frames', '2', '--script', script]);
  expectExit(bad, 2, 'set-bad');
  t.note(`bad set: ${firstLine(bad.stderr)}`);
  assert.match(bad.stderr, /line 2: unknown setting 'frames'/);
});

// F12 saves a dated PNG in the user's pictures folder (here a private HOME), pressed by a script.
test('f12: F12 saves the frame as a dated PNG in the pictures folder', async (t) => {
  const home = path.join(t.out, 'home');
  fs.rmSync(home, { recursive: true, force: true });
  fs.mkdirSync(path.join(home, 'Pictures'), { recursive: true });
  const script = path.join(t.out, 'f12.txt');
  fs.writeFileSync(script, '0.2 press F12\n0.25 release F12\n');
  const result = await t.run([...SMALL, '--frames', '12', '--dt', '0.05', '--script', script],
    { HOME: home, XDG_PICTURES_DIR: '' });
  expectExit(result, 0, 'F12 run');
  const saved = fs.readdirSync(path.join(home, 'Pictures'));
  t.note(`saved: ${saved.join(', ')}`);
  assert.equal(saved.length, 1, 'not exactly one screenshot in ~/Pictures');
  assert.match(saved[0], /^skyscape-\d{8}-\d{6}\.png$/);
  const image = decodePng(fs.readFileSync(path.join(home, 'Pictures', saved[0])));
  assert.equal(`${image.width}x${image.height}`, '320x180', 'the screenshot is not the window\'s size');
});

// The far view (--lod on): from 2000 m with a 50 km view the terrain reaches the haze, and
// below the skyline no pixel shows the sky through a hole (skyBelowSkyline in image.mjs; the
// page's test lod-holes makes the same check).
test('lod-holes: with --lod on a 50 km view from 2000 m has no holes below the skyline', async (t) => {
  const png = path.join(t.out, 'far-view.png');
  fs.rmSync(png, { force: true });
  // Over the default world's land, looking inland across its plains and hills.
  const s = await runUntilLoaded(t, 'far-view', ['--width', '480', '--height', '270', '--lod', 'on', '--view', '50000',
    '--pos', overLand(2000).join(','), '--heading', String(LAND.heading), '--hud', 'off', '--msaa', 'off', '--paused', 'on', '--screenshot', png], 20, 6);
  t.note(`${s.drawCalls} draws, ${s.triangles} triangles, patches by level ${JSON.stringify(s.patchesPerLevel)} ` +
    `after ${s.frames} frames`);
  assert.equal(s.lod, true);
  const { haze, near, counted, allowed } = skyBelowSkyline(decodePng(fs.readFileSync(png)));
  t.note(`haze ${show(haze)}; ${near} of ${counted} pixels below the skyline look like it`);
  assert.ok(near < allowed, `${near} of ${counted} pixels below the skyline show the sky`);
});

// Popping (--lod on): while patches change level, the morph keeps the terrain's geometry
// continuous, so no frame of a slow, steady flight changes much more than its neighbours.
//
// The flight: level 450 m above a plain of the default world (seed 1) whose ground under the
// flight is 130 m to 2.5 m, heading east at cruise speed, 1 m a frame (--dt 0.02), seen by the
// chase camera 5 m higher and about 22 m behind the plane, so its eye is 455 m above the ground
// under it; 1.2 to 3 km ahead, where the nodes change level, lie hills of 35 to 180 m. x below
// is relative to POP_ORIGIN (multiples of 4096 m: the node grid lies as at the world's origin).
// Level L serves distances up to 1024 m * 2^L (LodParams::baseRange), measured as
// sqrt(dx^2 + dz^2 + eye^2): level-1 nodes (256 m) split into level 0 once their near edge is
// sqrt(1024^2 - 455^2) = 917 m ahead, level-2 nodes (512 m) into level 1 at
// sqrt(2048^2 - 455^2) = 1997 m. So the nodes straight ahead at x = 1280..1536 change level when
// the camera passes x = 363 (frame ~138) and those at x = 2560..3072 at x = 563 (frame ~339),
// both in the frames judged (101..350; the view has loaded by frame 100). The same flight with
// the morph switched off must pop there, which proves it.
//
// What is compared: each frame with the one before, as the mean absolute difference in each of
// 24 horizontal bands (30 px each) of a tall 320 x 720 window. A pop is local, and over a whole
// frame the motion of the near terrain buries it (with the morph off the whole frame's
// difference rises only 1.25x at a pop); the tall window gives pixels four times finer than
// 320 x 180 at about the same cost (its narrow view holds fewer patches), so a level-0 cell
// (4 m) at its range (1280 m) spans 2 px instead of half a pixel. MSAA is off: llvmpipe's
// multisampling triples the cost, and the measure sees pops as well without. A frame pops where
// a band's difference exceeds POP_RATIO times that band's median over the flight (taken as at
// least 0.1, so that bands of still sky stay quiet). The terrain is drawn as a person sees it
// (terrain.frag): heights, normals and colours all morph. Measured here on the continents'
// plain: 1.19x at most with the morph; with it off (morph factor 0) 2.53x and 2.63x at frames 138
// and 339, the two level changes. (On classic's low coast, where this flight was first flown:
// 1.73x with the morph, 3.1x and 2.9x without; before the normals and colours morphed too, 2.8x
// and 12x with the height morph alone.)
const POP_RATIO = 2;
const POP_ORIGIN = { x: 0, z: -32768, ground: 130 };
test('lod-popping: with --lod on a slow flight across level changes does not pop', async (t) => {
  const frames = 350, judgedFrom = 100, height = 720, bands = 24;
  const rows = (band) => `rows ${(band * height) / bands}..${((band + 1) * height) / bands - 1}`;
  const script = path.join(t.out, 'popping-flight.txt');
  fs.writeFileSync(script, '0.0 axis throttle 0.4166667\n');  // holds classic's cruise speed (50 m/s), as in test far-out
  const source = path.join(REPO_ROOT, 'shaders');
  const shaderDir = (name, patchVertex) => {
    const dir = path.join(t.out, `popping-shaders-${name}`);
    fs.rmSync(dir, { recursive: true, force: true });
    fs.mkdirSync(dir);
    for (const file of fs.readdirSync(source).filter((n) => /\.(vert|frag|glsl)$/.test(n))) {
      fs.copyFileSync(path.join(source, file), path.join(dir, file));
    }
    const vert = path.join(dir, 'terrain.vert');
    fs.writeFileSync(vert, patchVertex(fs.readFileSync(vert, 'utf8')));
    return dir;
  };
  const morphOff = (text) => {
    const patched = text.replace(/float k = [^;]*;/, 'float k = 0.0;');
    assert.notEqual(patched, text, 'terrain.vert has no "float k = ...;" morph factor to switch off: update test o');
    return patched;
  };

  // Flies once; resolves to the flight's stats and, per judged frame, its band differences.
  const fly = async (name, shaders) => {
    const dir = path.join(t.out, `popping-${name}`);
    fs.rmSync(dir, { recursive: true, force: true });
    fs.mkdirSync(dir);
    const s = await runFrames(t, `popping-${name}`, ['--width', '320', '--height', String(height), '--lod', 'on', '--view', '4000',
      '--pos', `${POP_ORIGIN.x + 250},${POP_ORIGIN.ground + 450},${POP_ORIGIN.z}`, '--heading', '0', '--hud', 'off', '--msaa', 'off',
      '--flight', 'classic', '--dt', '0.02', '--script', script,
      '--shader-dir', shaders, '--screenshot-dir', dir], frames);
    assert.ok(s.loadedFrame > 0 && s.loadedFrame <= judgedFrom,
      `${name}: the view was loaded at frame ${s.loadedFrame}, not by frame ${judgedFrom}`);
    assert.equal(s.crashed, false, `${name}: crashed`);
    assert.ok(Math.abs(s.position[0] - POP_ORIGIN.x - 600) < 5 && Math.abs(s.position[1] - POP_ORIGIN.ground - 450) < 1 &&
      Math.abs(s.position[2] - POP_ORIGIN.z) < 1,
      `${name}: not the level flight east the test expects: ${showStats(s)}`);
    const shot = (n) => decodePng(fs.readFileSync(path.join(dir, `frame-${String(n).padStart(6, '0')}.png`)));
    const diffs = [];  // diffs[i]: frame judgedFrom + 1 + i against the one before
    let previous = shot(judgedFrom);
    for (let n = judgedFrom + 1; n <= frames; ++n) {
      const image = shot(n);
      diffs.push(bandDifferences(previous, image, bands));
      previous = image;
    }
    fs.rmSync(dir, { recursive: true, force: true });  // 350 frames: judged, then gone
    return { s, diffs };
  };
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  const measure = (diffs) => {
    const whole = diffs.map((d) => d.reduce((a, b) => a + b, 0) / bands);  // bands of equal size
    const medians = Array.from({ length: bands }, (_, b) => Math.max(median(diffs.map((d) => d[b])), 0.1));
    const pops = diffs.map((d, i) => {
      const ratios = d.map((v, b) => v / medians[b]);
      const ratio = Math.max(...ratios);
      return { frame: judgedFrom + 1 + i, ratio, band: ratios.indexOf(ratio) };
    });
    const worst = pops.reduce((a, b) => (b.ratio > a.ratio ? b : a));
    return { wholeMedian: median(whole), wholeMax: Math.max(...whole), pops, worst };
  };
  const figures = (m) => `whole frame: median ${m.wholeMedian.toFixed(3)}, max ${m.wholeMax.toFixed(3)} ` +
    `(${(m.wholeMax / m.wholeMedian).toFixed(2)}x); worst band ${m.worst.ratio.toFixed(2)}x its median at frame ` +
    `${m.worst.frame}, ${rows(m.worst.band)}`;

  const morph = measure((await fly('morph', shaderDir('morph', (text) => text))).diffs);
  const off = measure((await fly('no-morph', shaderDir('no-morph', morphOff))).diffs);
  const popped = off.pops.filter((p) => p.ratio >= POP_RATIO);
  // Level changes: popped frames more than 10 frames apart (the nodes of one row may split a frame apart).
  const changes = popped.filter((p, i) => i === 0 || p.frame - popped[i - 1].frame > 10).length;
  t.note(`morph on:  ${figures(morph)}`);
  t.note(`morph off: ${figures(off)}; pops at ${popped.map((p) => `frame ${p.frame} (${p.ratio.toFixed(2)}x)`).join(', ')}`);
  assert.ok(morph.worst.ratio < POP_RATIO,
    `a pop: frame ${morph.worst.frame} changed ${morph.worst.ratio.toFixed(2)}x the usual in ${rows(morph.worst.band)}`);
  assert.ok(changes >= 2, `with the morph off the flight popped at ${changes} level change(s), not 2: it no longer ` +
    'crosses them in view, or the measure no longer sees a pop');
});

// Streaming keeps up with the far view too (--lod on, 50 km): at full boost the ground track
// ahead (up to where the fog has nearly hidden it, 37 km) is always covered by a ready patch of
// some level, coarse levels standing in while finer ones are built. Holes are counted from the
// frame the whole view has first loaded (loadedFrame), which takes a couple of hundred frames at
// 50 km (six uploads a frame), so the plane cruises until then and only boosts after it: every
// boosted frame is judged. As in test boost-streaming, 20 s at full boost, in the classic model.
test('lod-boost: with --lod on and a 50 km view a flight at full boost never shows a hole', async (t) => {
  const dt = 0.05, boostSeconds = 20;
  for (let cruiseFrames = 300; ; cruiseFrames *= 2) {
    const cruise = cruiseFrames * dt;
    const script = path.join(t.out, 'far-boost.txt');
    fs.writeFileSync(script, `0.0 axis throttle 0.4166667\n${cruise} press SHIFT\n`);
    const start = overLand(450);  // over the default world's land all the way, as in test boost-streaming
    const s = await runFrames(t, 'far-boost', ['--width', '160', '--height', '90', '--lod', 'on', '--view', '50000',
      '--hud', 'off', '--msaa', 'off', '--flight', 'classic', '--pos', start.join(','), '--heading', String(LAND.heading),
      '--dt', String(dt), '--script', script], cruiseFrames + boostSeconds / dt);
    if (s.loadedFrame === 0 || s.loadedFrame > cruiseFrames) {
      t.note(`the view had not loaded by frame ${cruiseFrames} (loadedFrame ${s.loadedFrame}): cruising longer`);
      assert.ok(cruiseFrames < 1200, `the 50 km view had not loaded after ${cruiseFrames} frames of cruise`);
      continue;
    }
    const travelled = Math.hypot(s.position[0] - start[0], s.position[2] - start[2]) - 50 * cruise;  // at boost
    t.note(`loaded at frame ${s.loadedFrame}, boost from frame ${cruiseFrames}: ${travelled.toFixed(0)} m in ` +
      `${boostSeconds} s at up to ${s.speed.toFixed(0)} m/s; ${s.holeFrames} frames with a hole ahead; ` +
      `patches by level ${JSON.stringify(s.patchesPerLevel)}, ${s.tiles} tiles; ${s.workers} worker threads`);
    assert.equal(s.lod, true);
    assert.ok(s.speed > 200 && travelled > 3000, 'the boost did not reach full speed');
    assert.equal(s.crashed, false, 'crashed on the way');
    assert.ok(s.workers >= 1, 'no worker threads: the main thread builds the tiles itself');
    assert.equal(s.holeFrames, 0, 'the terrain ahead was missing in some frames');
    return;
  }
});

// ---- The ground and the sea up close (#13) ------------------------------------------------------

// Still pictures of the continents world from the cockpit (no aircraft in the way): paused, so
// the waves' clock stands at 0 and every run with the same flags draws the same picture.
async function continentsStill(t, name, flags, { width = 480, height = 270, view = 4000 } = {}) {
  const script = path.join(t.out, 'cockpit.txt');
  fs.writeFileSync(script, '0.0 press C\n0.0 release C\n');
  const png = path.join(t.out, `${name}.png`);
  fs.rmSync(png, { force: true });
  // The classic flight model starts with the nose level (aero's trim raises it by the angle of
  // attack, a few degrees), so these stills look where their rows were chosen for.
  const s = await runUntilLoaded(t, name, ['--terrain', 'continents', '--flight', 'classic', '--width', String(width),
    '--height', String(height), '--view', String(view), '--hud', 'off', '--msaa', 'off', '--paused', 'on',
    '--script', script, '--screenshot', png, ...flags], 40);
  assert.equal(s.view, 'cockpit', `${name}: not the cockpit view`);
  return { s, image: decodePng(fs.readFileSync(png)) };
}

const pixelAt = (image, x, y) => {
  const i = (y * image.width + x) * image.channels;
  return { r: image.pixels[i], g: image.pixels[i + 1], b: image.pixels[i + 2] };
};

/* Mean absolute luminance step to the right and downward neighbour over rows y0..y1-1: how busy the picture is. */
function localVariation(image, y0, y1) {
  let sum = 0, n = 0;
  for (let y = y0; y < y1 - 1; ++y) {
    for (let x = 0; x < image.width - 1; ++x) {
      const l = luminance(pixelAt(image, x, y));
      sum += Math.abs(luminance(pixelAt(image, x + 1, y)) - l) + Math.abs(luminance(pixelAt(image, x, y + 1)) - l);
      n += 2;
    }
  }
  return sum / n;
}

/* Mean absolute difference per channel (0-255) of two pictures over rows y0..y1-1. */
function meanDifference(a, b, y0, y1) {
  let sum = 0;
  for (let y = y0; y < y1; ++y) {
    for (let x = 0; x < a.width; ++x) sum += colourDistance(pixelAt(a, x, y), pixelAt(b, x, y));
  }
  return sum / ((y1 - y0) * a.width * 3);
}

// Close-up detail (--detail, continents): a low pass over a forest. With it, the ground near the
// camera is no flat colour (pixel-to-pixel variation several times that without), while the
// ground beyond 1800 m, where the detail has faded out (terrain.frag: gone by 1500 m), is the same
// picture. Level flight: the row of a flat ground point D metres ahead lies (eye height / D) *
// focal length below the horizon (the middle row), with 60 degrees of vertical view.
test('detail: --detail on gives the near ground texture and leaves the far view as it was', async (t) => {
  const at = ['--pos', '-3000,110,3000', '--heading', '180', '--trees', 'off'];  // the ground, not the woods on it
  const on = await continentsStill(t, 'detail-on', [...at, '--detail', 'on']);
  const off = await continentsStill(t, 'detail-off', [...at, '--detail', 'off']);
  assert.equal(on.s.detail, true);
  assert.equal(off.s.detail, false);
  const { height } = on.image;
  const eye = on.s.cameraPosition[1] - on.s.groundHeight;
  const focal = (height / 2) / Math.tan(Math.PI / 6);
  const farRow = Math.floor(height / 2 + (focal * eye) / 1800);  // rows above it: ground beyond 1800 m (or sky)
  const nearRow = Math.floor(height * 0.75);                      // rows below it: ground within ~3 eye heights
  const variation = { on: localVariation(on.image, nearRow, height), off: localVariation(off.image, nearRow, height) };
  const far = meanDifference(on.image, off.image, Math.floor(height / 2) - 20, farRow);
  const near = meanDifference(on.image, off.image, nearRow, height);
  t.note(`eye ${eye.toFixed(0)} m above the ground; near rows ${nearRow}..${height - 1}: variation ${variation.on.toFixed(2)} ` +
    `with detail, ${variation.off.toFixed(2)} without, difference ${near.toFixed(2)}; far rows ..${farRow - 1}: ` +
    `difference ${far.toFixed(3)} per channel; frame ${on.s.recentFrameMs.toFixed(0)} / ${off.s.recentFrameMs.toFixed(0)} ms`);
  assert.ok(variation.on > 3 * variation.off && variation.on > 1.5,
    `the near ground is not more varied with detail: ${variation.on.toFixed(2)} against ${variation.off.toFixed(2)}`);
  assert.ok(far < 0.5, `the far view changed with the detail: ${far.toFixed(3)} per channel`);
});

// The sea's ripples repeat only every 4096 m (the noise's period: shaders/surface_noise.glsl),
// once 256 m (the old sine waves' period, whose grid showed up close). The same low view of the
// open sea from two places 256 m apart must differ; 4096 m apart it is the same picture, which
// shows that the pattern runs on across patches from the double-precision origins. The view is
// towards the sun, whose glints show the ripples.
test('ripples: sea ripples do not repeat every 256 m, and repeat exactly every 4096 m', async (t) => {
  const view = (x) => continentsStill(t, `sea-${x}`, ['--pos', `${x},12,3000`, '--heading', '200'], { view: 2000 });
  const [a, b, c] = [await view(3000), await view(3256), await view(7096)];
  for (const { s } of [a, b, c]) assert.ok(s.groundHeight <= 0, `not over the sea: ${showStats(s)}`);
  const { height } = a.image, from = Math.floor(height * 0.6);
  const shifted = meanDifference(a.image, b.image, from, height), period = meanDifference(a.image, c.image, from, height);
  const busy = localVariation(a.image, from, height);
  t.note(`near sea (rows ${from}..): ripple variation ${busy.toFixed(2)}; 256 m on: difference ${shifted.toFixed(2)}, ` +
    `4096 m on: ${period.toFixed(3)} per channel`);
  assert.ok(busy > 0.5, `no ripples on the near sea (variation ${busy.toFixed(2)})`);
  assert.ok(shifted > 1.5, `the sea 256 m on looks the same: ${shifted.toFixed(2)} per channel`);
  assert.ok(period < 0.25 * shifted, `the sea one period (4096 m) on is not the same picture: ${period.toFixed(3)}`);
});

// The coast seen from 3 km up, on coarse levels of detail (cells of 32 m and more): where the
// sand was in the vertex colours it came and went along the coast in spikes at the vertices,
// and water often met the grass; drawn per fragment it is an unbroken line. Every row of the
// lower part of the picture is scanned both ways for the first land pixel after a run of water;
// that pixel or its neighbour must be sand in nearly all of them (0.40 with the vertex colours).
test('sand: from high up the coast has an unbroken band of sand', async (t) => {
  const { image } = await continentsStill(t, 'coast', ['--pos', '-3000,3000,-4000', '--heading', '90'],
    { width: 640, height: 360, view: 30000 });
  // Through 3 km of air (--air scattering) the land turns blue-green and the sand pale grey (with
  // the fog's painted sky they kept their green and yellow): water is the clearly blue (g well
  // below b), sand the bright and not bluish.
  const water = (p) => p.b > p.r + 25 && p.b > 60 && p.g < p.b - 30;
  const sand = (p) => p.r > 90 && p.r >= p.b - 10 && p.r >= p.g - 8;
  let coasts = 0, sandy = 0;
  for (let y = Math.floor(image.height * 0.72); y < image.height; ++y) {
    for (const step of [1, -1]) {
      let x = step > 0 ? 0 : image.width - 1, run = 0;
      for (; x >= 0 && x < image.width; x += step) {
        if (water(pixelAt(image, x, y))) ++run;
        else if (run >= 4) break;
        else run = 0;
      }
      if (x < 0 || x >= image.width || x + step < 0 || x + step >= image.width) continue;
      ++coasts;
      sandy += sand(pixelAt(image, x, y)) || sand(pixelAt(image, x + step, y));
    }
  }
  t.note(`${sandy} of ${coasts} crossings from water to land are sand`);
  assert.ok(coasts >= 50, `too few coast crossings in the picture (${coasts}): not the scene this test expects`);
  assert.ok(sandy >= 0.9 * coasts, `the sand band breaks: ${sandy} of ${coasts} crossings from water to land are sand`);
});


// The aero flight model (--flight aero; its physics are unit-tested in test_aero.cpp): in the
// binary, hands off at 1500 m over the sea it holds its height and speed for 20 s (no hidden
// gravity-free path); with the stick held back and the lever closed it stalls within 5 s, the
// stats and the HUD say so, and by 8 s the nose has dropped, still flying.
test('aero: with --flight aero the plane trims hands off, a hard pull stalls and drops the nose, the cockpit shows its instruments', async (t) => {
  const common = ['--flight', 'aero', '--pos', '0,1500,0', '--heading', '0', '--width', '320', '--height', '180',
    '--hud', 'off', '--msaa', 'off', '--dt', String(1 / 30)];
  const level = await runFrames(t, 'aero-level', common, 600);
  t.note(`hands off, 20 s: y ${level.position[1].toFixed(1)} m, ${level.speed.toFixed(1)} m/s, ` +
    `angle of attack ${level.angleOfAttackDeg.toFixed(1)} deg`);
  assert.equal(level.flight, 'aero');
  assert.equal(level.crashed, false);
  assert.ok(Math.abs(level.position[1] - 1500) < 10, `hands off it left its height: ${level.position[1]}`);
  assert.ok(Math.abs(level.speed - 50) < 2, `hands off it left its speed: ${level.speed}`);
  assert.equal(level.stallWarning, false);
  const script = path.join(t.out, 'aero-pull.txt');
  fs.writeFileSync(script, '0.0 axis pitch 1.0\n0.0 axis throttle -1\n');
  const at5 = await runFrames(t, 'aero-pull-5s', [...common, '--script', script], 150);
  const at8 = await runFrames(t, 'aero-pull-8s', [...common, '--script', script], 240);
  t.note(`pulled: at 5 s ${at5.speed.toFixed(1)} m/s, pitch ${at5.pitchDeg.toFixed(1)}, alpha ` +
    `${at5.angleOfAttackDeg.toFixed(1)} deg, stalled ${at5.stalled}; at 8 s pitch ${at8.pitchDeg.toFixed(1)} deg`);
  assert.equal(at5.stalled, true, 'no stall with the stick held back and the lever closed');
  assert.equal(at5.stallWarning, true);
  assert.ok(at8.pitchDeg < at5.pitchDeg - 10, `the nose did not drop: pitch ${at5.pitchDeg} then ${at8.pitchDeg}`);
  assert.equal(at8.crashed, false);

  // The cockpit view (C) draws its horizon, pitch ladder and flight-path marker in the
  // instruments' green, and its panel across the bottom quarter (its grey, and the dials' white
  // needles and figures); the chase view has none of it.
  const instrumentPixels = async (name, scriptText) => {
    const file = path.join(t.out, `${name}.txt`);
    fs.writeFileSync(file, scriptText);
    const png = path.join(t.out, `${name}.png`);
    fs.rmSync(png, { force: true });
    await runFrames(t, name, ['--flight', 'aero', '--pos', '0,1500,0', '--width', '960', '--height', '540', '--msaa', 'off',
      '--dt', String(1 / 30), '--script', file, '--screenshot', png], 20);
    const image = decodePng(fs.readFileSync(png));
    let green = 0, panel = 0, white = 0;
    const panelFrom = Math.ceil(image.height * 0.78) * image.width * image.channels;
    for (let i = 0; i < image.pixels.length; i += image.channels) {
      const [r, g, b] = [image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]];
      green += g > 200 && r > 90 && r < 170 && b > 100 && b < 180 && g - r > 70;
      if (i < panelFrom) continue;
      panel += r === 44 && g === 46 && b === 50;
      white += r > 200 && g > 200 && b > 200;
    }
    return { green, panel: panel / (image.width * (image.height - Math.ceil(image.height * 0.78))), white };
  };
  const cockpit = await instrumentPixels('aero-cockpit', '0.0 press C\n0.1 release C\n');
  const chase = await instrumentPixels('aero-chase', '');
  t.note(`instrument-green pixels: cockpit ${cockpit.green}, chase ${chase.green}; the bottom fifth: panel grey ` +
    `${(100 * cockpit.panel).toFixed(0)} % and ${cockpit.white} white pixels in the cockpit, ${(100 * chase.panel).toFixed(0)} % ` +
    `in the chase view`);
  assert.ok(cockpit.green > 400, `the cockpit view shows no instruments (${cockpit.green} green pixels)`);
  assert.ok(chase.green < cockpit.green / 10, `the chase view shows the instruments' green too (${chase.green})`);
  assert.ok(cockpit.panel > 0.3 && cockpit.white > 150, 'the cockpit view has no panel of dials across its bottom');
  assert.ok(chase.panel < 0.01, 'the chase view shows the cockpit\'s panel');
});

// The HUD fits the view: on a small one (640 x 360) its compact layout covers a small corner,
// on a large one (1280 x 720) the pilot's panel shows; H cycles pilot, full (the developer's
// figures), compact, hidden, and the choice is saved: the next run opens with it.
test('hud-layout: the HUD is compact on a small view, H cycles it and the choice is kept', async (t) => {
  const settings = path.join(t.out, 'hud-settings.ini');
  fs.rmSync(settings, { force: true });
  const run = async (name, width, height, script) => {
    // In flight: on the runway an "on the ground" line and the start's message head the panel.
    const args = ['--width', String(width), '--height', String(height), '--msaa', 'off', '--settings', settings, '--dt', String(1 / 30),
      '--runway-start', 'off'];
    if (script) {
      const file = path.join(t.out, `${name}.txt`);
      fs.writeFileSync(file, script);
      args.push('--script', file);
    }
    const s = await runFrames(t, name, args, 20);
    const [x, y, w, h] = s.hudRect;
    t.note(`${name} (${width}x${height}): ${s.hudLayout}, panel ${w}x${h} at ${x},${y} (${((100 * w * h) / (width * height)).toFixed(1)} % of the view)`);
    return s;
  };
  const small = await run('hud-small', 640, 360);
  assert.equal(small.hudLayout, 'compact');
  const [x, y, w, h] = small.hudRect;
  assert.ok(w * h < 0.15 * 640 * 360, `the compact HUD covers ${w}x${h} of 640x360`);
  assert.ok(x >= 0 && y >= 0 && x + w <= 640 && y + h <= 360, 'the compact HUD leaves the view');
  const large = await run('hud-large', 1280, 720);
  assert.equal(large.hudLayout, 'pilot', 'a large view does not show the pilot\'s HUD');
  assert.ok(large.hudRect[3] > h, 'the pilot\'s panel is no taller than the compact one');

  const hidden = await run('hud-hide', 640, 360, '0.3 press H\n0.4 release H\n');
  assert.equal(hidden.hudLayout, 'hidden', 'H on the compact HUD hides it');
  assert.deepEqual(hidden.hudRect, [0, 0, 0, 0]);
  assert.match(fs.readFileSync(settings, 'utf8'), /^hud-layout=hidden$/m, 'the choice was not saved');
  const kept = await run('hud-kept', 1280, 720);
  assert.equal(kept.hudLayout, 'hidden', 'the next run forgot the hidden HUD');
  const back = await run('hud-back', 1280, 720, '0.3 press H\n0.4 release H\n');
  assert.equal(back.hudLayout, 'pilot', 'H on the hidden HUD does not bring the pilot\'s one');
  const full = await run('hud-full', 1280, 720, '0.3 press H\n0.4 release H\n');
  assert.equal(full.hudLayout, 'full', 'H on the pilot\'s HUD does not bring the full one');
  assert.ok(full.hudRect[3] > large.hudRect[3] + 80, 'the full panel (the developer\'s figures) is no taller than the pilot\'s');

});

// The air (--air, core/sky/air_preset.h): scattering, the default, bakes the atmosphere's tables
// (at start, and again for a new time of day, altitude band or view distance) and says what they
// cost; fog, the original design's, bakes none; a bad value is a usage error like any other.
test('air: --air scattering bakes its tables and reports them, --air fog bakes none, a bad value exits 2', async (t) => {
  const at = [...SMALL, '--pos', overLand(300).join(','), '--heading', String(LAND.heading), '--time', '12'];
  const scattering = await runFrames(t, 'air-scattering', at, 3);
  t.note(`scattering: ${scattering.airBakes} bake(s), the last ${scattering.airBakeMs.toFixed(1)} ms, ` +
    `the atmosphere's own tables ${scattering.airSetupMs.toFixed(1)} ms (a person's clock: reported, not judged)`);
  assert.equal(scattering.air, 'scattering', 'the default air is not scattering');
  assert.ok(scattering.airBakes >= 1 && scattering.airBakeMs > 0 && scattering.airSetupMs > 0, 'no bake reported');
  const fog = await runFrames(t, 'air-fog', [...at, '--air', 'fog'], 3);
  assert.equal(fog.air, 'fog');
  assert.equal(fog.airBakes, 0, '--air fog baked the atmosphere');

  const result = await t.run(['--air', 'smog']);
  t.note(`--air smog: exit ${result.code}, "${firstLine(result.stderr)}"`);
  expectExit(result, 2, '--air smog');
  const lines = result.stderr.split('\n');
  assert.equal(lines[0], "skyscape: invalid value 'smog' for --air (expected scattering or fog)");
  assert.match(lines[1] ?? '', /^usage:/, `no usage after the error: "${lines[1]}"`);
});

// The binary's own figure of its heap (core/report/heap.h), which the soak compares round by
// round: sampled at the first frame of each simulated minute, so a run of 150 s has two.
test('heap: the stats give the allocator\'s heap in use at each simulated minute', async (t) => {
  const s = await runFrames(t, 'heap', [...SMALL, '--dt', '1'], 150);
  t.note(`simulated ${s.simTime} s: heap ${JSON.stringify(s.heapMBByMinute)} MB`);
  assert.equal(s.heapMBByMinute.length, 2, 'not one sample a simulated minute');
  for (const mb of s.heapMBByMinute) assert.ok(mb > 1 && mb < 4096, `an unlikely heap: ${mb} MB`);
});

// The sun's shadows (--shadows): auto is high on the desktop, four cascades drawn in a shadow pass
// of their own; off draws none; a sun below the horizon casts none, but the moon, once it leads
// the light at night (core/sky/night.h), casts its own; a bad value exits 2.
test('shadows: --shadows auto draws four cascades here, off and a moonless night none, the moon its own, a bad value exits 2', async (t) => {
  const at = [...SMALL, '--pos', overLand(300).join(','), '--heading', String(LAND.heading), '--time', '15'];
  const auto = await runFrames(t, 'shadows-auto', at, 3);
  t.note(`auto: ${auto.shadows}, ${auto.shadowCascades} cascades, ${auto.shadowDrawCalls} shadow draw calls, ` +
    `${auto.drawCalls} for the view`);
  assert.equal(auto.shadows, 'high', 'auto is not high on the desktop');
  assert.equal(auto.shadowCascades, 4);
  assert.ok(auto.shadowDrawCalls >= 4, 'the shadow pass drew nothing');
  const off = await runFrames(t, 'shadows-off', [...at, '--shadows', 'off'], 3);
  assert.equal(off.shadows, 'off');
  assert.equal(off.shadowCascades, 0);
  assert.equal(off.shadowDrawCalls, 0, '--shadows off drew a shadow pass');
  const low = await runFrames(t, 'shadows-low-night', [...at, '--shadows', 'low', '--time', '1', '--moon', '0'], 3);
  assert.equal(low.shadows, 'low');
  assert.equal(low.light, 'sun', 'a new moon led the light');
  assert.equal(low.shadowCascades, 0, 'the sun below the horizon cast shadows');
  const moonlit = await runFrames(t, 'shadows-low-moon', [...at, '--shadows', 'low', '--time', '1', '--moon', '10'], 3);
  t.note(`1:00 under a moon 10 days old: lit by the ${moonlit.light}, ${moonlit.shadowCascades} cascades`);
  assert.equal(moonlit.light, 'moon', 'the moon, up at 1:00, does not lead the light');
  assert.equal(moonlit.shadowCascades, 3, 'the moon casts no shadows');

  const result = await t.run(['--shadows', 'ultra']);
  t.note(`--shadows ultra: exit ${result.code}, "${firstLine(result.stderr)}"`);
  expectExit(result, 2, '--shadows ultra');
  assert.equal(firstLine(result.stderr), "skyscape: invalid value 'ultra' for --shadows (expected auto or off or low or high)");
});

// The forests (--trees): auto is high on the desktop in the continents; 100 m over the densest
// forest of the default world it draws near meshes and far cards in at most 3 draw calls (4 in the
// shadows) within the budgets (400 k tree triangles, 10 draw calls in the view); over the open sea
// and with --trees off none; classic has none unless asked. A level flight 3 m over the forest is
// a crash into a tree, and with --trees off it flies on. A bad value exits 2.
const FOREST = { x: -7300, ground: 202.67, z: 2100, heading: 20 };
test('trees: --trees draws the forest near and far within its budgets, none over the sea or when off; 3 m over it a tree is hit', async (t) => {
  const over = (height) => ['--pos', [FOREST.x, FOREST.ground + height, FOREST.z].join(','), '--heading', String(FOREST.heading)];
  const view = [...SMALL, '--view', '4096', '--paused', 'on'];  // the far trees reach 2 km
  const high = await runUntilLoaded(t, 'trees-auto', [...view, ...over(100)], 30);
  t.note(`auto over the forest: ${high.trees}, ${high.treeInstances.mesh} meshes + ${high.treeInstances.card} cards, ` +
    `${high.treeTriangles} tree triangles, ${high.treeDrawCalls} + ${high.treeShadowDrawCalls} shadow draw calls, ` +
    `${high.drawCalls} in the view, ${high.treeMB.toFixed(2)} MB`);
  assert.equal(high.trees, 'high', 'auto is not high on the desktop');
  assert.ok(high.treeInstances.mesh > 500 && high.treeInstances.card > 1000, 'too few trees over the forest');
  assert.ok(high.treeDrawCalls >= 2 && high.treeDrawCalls <= 3, `${high.treeDrawCalls} tree draw calls`);
  assert.ok(high.treeShadowDrawCalls >= 2 && high.treeShadowDrawCalls <= 4, `${high.treeShadowDrawCalls} in the shadows`);
  assert.ok(high.treeTriangles <= 400000, `${high.treeTriangles} tree triangles, over the budget of 400 k`);
  assert.ok(high.drawCalls <= 10, `${high.drawCalls} draw calls in the view, over the budget of 10`);
  const low = await runUntilLoaded(t, 'trees-low', [...view, ...over(100), '--trees', 'low'], 30);
  assert.equal(low.trees, 'low');
  assert.ok(low.treeTriangles < high.treeTriangles / 2 && low.treeInstances.mesh > 0, `low: ${low.treeTriangles} triangles`);
  const off = await runUntilLoaded(t, 'trees-off', [...view, ...over(100), '--trees', 'off'], 30);
  assert.equal(off.trees, 'off');
  assert.deepEqual(off.treeInstances, { mesh: 0, card: 0 }, '--trees off drew trees');
  assert.equal(off.treeTriangles, 0);
  const sea = await runUntilLoaded(t, 'trees-sea', [...view, '--pos', '0,300,0', '--heading', '0'], 30);
  assert.equal(sea.groundHeight, 0, 'not over the sea');
  assert.deepEqual(sea.treeInstances, { mesh: 0, card: 0 }, 'trees over the open sea');
  const classic = await runFrames(t, 'trees-classic', [...view, '--terrain', 'classic'], 3);
  assert.equal(classic.trees, 'off', 'classic has trees unasked');

  // 1.5 s of level flight (the classic model, 50 m/s) 3 m above the forest floor.
  const low3 = ['--width', '160', '--height', '90', '--view', '1024', '--flight', 'classic', ...over(3), '--dt', String(1 / 60)];
  const hit = await runFrames(t, 'trees-crash', low3, 90);
  t.note(`3 m over the forest: crashed ${hit.crashed} (${hit.crashCause}) at ${hit.position.map((v) => v.toFixed(1)).join(', ')}`);
  assert.equal(hit.crashed, true, 'flew through the forest');
  assert.equal(hit.crashCause, 'tree');
  const through = await runFrames(t, 'trees-crash-off', [...low3, '--trees', 'off'], 90);
  assert.equal(through.crashed, false, `with --trees off it crashed into the ${through.crashCause}`);

  const result = await t.run(['--trees', 'many']);
  expectExit(result, 2, '--trees many');
  assert.equal(firstLine(result.stderr), "skyscape: invalid value 'many' for --trees (expected auto or off or low or high)");
});

/* The clear sky between the clouds in the top `rows` (a fraction): the mean of the tenth of its pixels bluest against red. */
function clearSky(image, rows) {
  const pixels = [];
  for (let y = 0; y < Math.floor(image.height * rows); ++y) {
    for (let x = 0; x < image.width; ++x) {
      const i = (y * image.width + x) * image.channels;
      pixels.push({ r: image.pixels[i], g: image.pixels[i + 1], b: image.pixels[i + 2] });
    }
  }
  pixels.sort((p, q) => (q.b - q.r) - (p.b - p.r));
  const bluest = pixels.slice(0, Math.max(1, Math.floor(pixels.length / 10)));
  const mean = (k) => Math.round(bluest.reduce((sum, p) => sum + p[k], 0) / bluest.length);
  return { r: mean('r'), g: mean('g'), b: mean('b') };
}

// The sky follows the time of day (the model's, not a painted gradient): a blue sky overhead at
// noon, a warm horizon towards the setting sun, a dark blue one at dusk (a moonless one: the
// moon would light the clouds grey). And the tables follow
// the eye: a climb of a few hundred metres bakes them again for the new altitude, off the main
// thread, and the same climb twice bakes the same tables.
test('sky-time: the sky follows --time from noon to dusk, and a climb bakes the air again', async (t) => {
  const still = async (name, time) => {
    const png = path.join(t.out, `${name}.png`);
    fs.rmSync(png, { force: true });
    const s = await runFrames(t, name, [...SMALL, '--pos', overLand(300).join(','), '--heading', '180', '--time', String(time),
      '--moon', '0', '--hud', 'off', '--msaa', 'off', '--paused', 'on', '--screenshot', png], 3);
    const image = decodePng(fs.readFileSync(png));
    const top = clearSky(image, 0.1);
    const horizon = meanColour(image, { x0: 0, y0: 0.42, x1: 1, y1: 0.48 });
    t.note(`${time} h: clear sky overhead ${show(top)}, just above the horizon ${show(horizon)}`);
    return { s, top, horizon };
  };
  const noon = await still('air-noon', 12), sunset = await still('air-sunset', 17.8), dusk = await still('air-dusk', 18.4);
  assert.ok(noon.top.b > noon.top.r + 60, `the noon sky is not blue: ${show(noon.top)}`);
  assert.ok(noon.horizon.b > noon.horizon.r && luminance(noon.horizon) > luminance(noon.top), 'the noon horizon is not pale blue');
  assert.ok(sunset.horizon.r > sunset.horizon.b + 30, `the horizon below the setting sun is not warm: ${show(sunset.horizon)}`);
  assert.ok(sunset.top.b > sunset.top.r, `the evening sky overhead is not blue: ${show(sunset.top)}`);
  assert.ok(dusk.top.b > dusk.top.r && luminance(dusk.top) < luminance(noon.top) / 3,
    `the dusk sky is not a dark blue: ${show(dusk.top)}`);

  // The climb in the classic model, which holds its speed in a steep climb (aero's would bleed it).
  const script = path.join(t.out, 'climb.txt');
  fs.writeFileSync(script, '0.0 axis pitch 1\n1.5 axis pitch 0\n');
  // The bakes of a climb run on a thread of their own, each applied three frames after it began:
  // two runs of the same script bake as often, and end with tables for the same altitude, to the bit.
  const climbed = (name) => runFrames(t, name, [...SMALL, '--flight', 'classic', '--pos', overLand(300).join(','),
    '--heading', String(LAND.heading), '--dt', '0.05', '--script', script], 200);
  const climb = await climbed('air-climb');
  t.note(`after ${climb.simTime.toFixed(1)} s: ${climb.position[1].toFixed(0)} m up, ${climb.airBakes} bakes, ` +
    `the last for ${climb.airAltitude.toFixed(1)} m, ${climb.airBakeMs.toFixed(1)} ms on its own thread`);
  assert.ok(climb.position[1] > 500, `the plane did not climb: ${showStats(climb)}`);
  assert.ok(climb.airBakes >= 2, 'a climb of more than 200 m did not bake the air again');
  assert.ok(climb.airAltitude > 400, `the last tables are for ${climb.airAltitude} m, not the climb's`);
  const again = await climbed('air-climb-again');
  assert.equal(again.airBakes, climb.airBakes, 'the second run baked a different number of times');
  assert.equal(again.airAltitude, climb.airAltitude, 'the second run\'s tables are for another altitude');
});

// Landing (docs/flight.md#landing): the aero model flown by a script down a 3-degree path onto
// Lindunis's runway 18 (from 2.4 km north of its centre, lever closed, the assist holding the
// path) touches down on its wheels and the brakes (B) stop it on the runway; the same plane pushed
// into a dive onto the runway crashes, the stats saying why.
test('landing: a scripted approach lands on Lindunis\'s runway and the brakes stop it; a dive onto it crashes', async (t) => {
  const approach = path.join(t.out, 'approach.txt'), dive = path.join(t.out, 'dive.txt');
  fs.writeFileSync(approach, '0 axis pitch -0.3\n0 press S\n0.5 release S\n0.6 axis pitch 0\n46 press B\n');
  fs.writeFileSync(dive, '0 axis pitch -1\n1 axis pitch 0\n');
  // From a point on the extended centre line (the runway heads 179 degrees: x drifts 0.0175 m a metre).
  const flyIn = (name, script, [north, height], frames, extra = []) => runFrames(t, name, [...SMALL, '--flight', 'aero', '--dt', '0.1',
    '--script', script, '--pos', `${LINDUNIS.x - 0.0175 * north},${height},${LINDUNIS.z - north}`, '--heading', '89', ...extra], frames);
  // With a settings file the run keeps its softest landings beside it, for the next run.
  const settings = path.join(t.out, 'landing-settings.ini'), kept = path.join(t.out, 'landing-settings-landings.txt');
  fs.rmSync(kept, { force: true });
  const landed = await flyIn('landing', approach, [2400, 254], 600, ['--settings', settings]);
  t.note(`landed: ${landed.landed} at ${landed.touchdownAt}: ${landed.touchdownSinkRate.toFixed(2)} m/s down, ` +
    `${landed.touchdownBankDeg.toFixed(2)} degrees of bank, ${landed.touchdownSpeed.toFixed(1)} m/s, centreline ` +
    `${landed.touchdownCentreline.toFixed(1)} m; after the brakes ${landed.speed.toFixed(2)} m/s at ${showStats(landed)}`);
  assert.equal(landed.crashed, false, `the approach crashed: ${landed.crashCause}`);
  assert.equal(landed.landed, true);
  assert.equal(landed.landings, 1);
  assert.equal(landed.touchdownAt, 'Lindunis 18/36');
  assert.ok(landed.touchdownSinkRate > 0.3 && landed.touchdownSinkRate < 3, 'not a gentle touchdown');
  assert.ok(landed.touchdownCentreline < 10, 'far off the centre line');
  assert.equal(landed.onGround, true, 'not on its wheels');
  assert.ok(landed.speed < 0.5, 'the brakes did not stop it');
  assert.ok(Math.abs(landed.position[1] - 1.2 - LINDUNIS.elevation) < 0.1, 'not on the runway\'s level');
  assert.ok(landed.position[2] < LINDUNIS.z + 900, 'it ran off the runway\'s end');
  const file = fs.readFileSync(kept, 'utf8');
  const next = await flyIn('landing-next', dive, [2400, 254], 3, ['--settings', settings]);
  t.note(`kept: ${JSON.stringify(file)}; the next run's record there ${next.landingRecord}`);
  assert.match(file, /^1 [0-9.e-]+ Lindunis 18\/36\n$/, 'the landing was not kept');
  assert.ok(Math.abs(Number(file.split(' ')[1]) - landed.touchdownSinkRate) < 1e-9, 'the kept sink rate is not the landing\'s');
  assert.ok(Math.abs(next.landingRecord - landed.touchdownSinkRate) < 1e-9, 'the next run does not know the record');
  const crashed = await flyIn('landing-dive', dive, [1030, 260], 60);  // it hits after 5 s, respawns 2 s later
  t.note(`dive: crashed ${crashed.crashed} (${crashed.crashCause}) at ${crashed.touchdownSinkRate.toFixed(1)} m/s down`);
  assert.equal(crashed.crashed, true, 'the dive onto the runway did not crash');
  assert.equal(crashed.crashCause, 'landing');
  assert.ok(crashed.touchdownSinkRate > 3);
  assert.equal(crashed.landings, 0);
});

// The airfields (docs/airfields.md): 10 km north of Lindunis, the nearest to the origin, at 900 m
// looking south from the cockpit at 22:00 under a half moon, its lights brighten pixels ahead,
// below the horizon, that are dark in the same view with --airfields off. By day none are drawn;
// the stats name the airfield, its distance and its bearing.
const LINDUNIS = { x: -5169, z: 3529, elevation: 158.6 };
test('runway-lights: a runway\'s lights show from 10 km at night, none by day or with --airfields off', async (t) => {
  const script = path.join(t.out, 'cockpit.txt');
  fs.writeFileSync(script, '0 press C\n0.05 release C\n');
  const look = async (name, extra) => {
    const png = path.join(t.out, `${name}.png`);
    fs.rmSync(png, { force: true });
    const s = await runFrames(t, name, ['--width', '320', '--height', '180', '--view', '12000', '--dt', '0.01', '--script', script,
      '--pos', `${LINDUNIS.x - 130},900,${LINDUNIS.z - 10000}`, '--heading', '90', '--hud', 'off', '--screenshot', png, ...extra], 10);
    return { s, image: decodePng(fs.readFileSync(png)) };
  };
  const night = await look('runway-lights-night', ['--time', '22', '--moon', '7.4']);
  const off = await look('runway-lights-off', ['--time', '22', '--moon', '7.4', '--airfields', 'off']);
  const day = await look('runway-lights-day', ['--time', '12']);
  // The pixels the lights brighten: where the night with airfields is much brighter than without.
  const at = (image, x, y) => {
    const i = (y * image.width + x) * image.channels;
    return luminance({ r: image.pixels[i], g: image.pixels[i + 1], b: image.pixels[i + 2] });
  };
  const lit = [];
  for (let y = 0; y < night.image.height; y++) {
    for (let x = 0; x < night.image.width; x++) if (at(night.image, x, y) - at(off.image, x, y) > 80) lit.push({ x, y });
  }
  const mean = (key) => lit.reduce((sum, p) => sum + p[key], 0) / Math.max(lit.length, 1);
  t.note(`22:00: ${night.s.airfield} ${(night.s.airfieldDistance / 1000).toFixed(1)} km at bearing ` +
    `${night.s.airfieldBearingDeg.toFixed(0)}, ${night.s.runwayLights} lights drawn, ${lit.length} pixels lit by them about ` +
    `(${mean('x').toFixed(0)}, ${mean('y').toFixed(0)}) of 320 x 180; noon ${day.s.runwayLights} lights drawn`);
  assert.equal(night.s.airfield, 'Lindunis 18/36');
  assert.ok(Math.abs(night.s.airfieldDistance - 10000) < 100, `the airfield is ${night.s.airfieldDistance} m away`);
  assert.ok(Math.abs(night.s.airfieldBearingDeg - 180) < 2, `the airfield bears ${night.s.airfieldBearingDeg}`);
  assert.ok(night.s.runwayLights > 500, 'too few runway lights drawn');
  assert.ok(lit.length >= 4, `the runway's lights do not show from 10 km: ${lit.length} pixels lit`);
  // Ahead and below the horizon: 740 m down at 10 km is 4 degrees, 12 of 180 pixels under the middle.
  assert.ok(Math.abs(mean('x') - 160) < 30 && mean('y') > 95 && mean('y') < 150, 'the lights are not where the runway is');
  assert.equal(off.s.airfield, '', '--airfields off still has an airfield');
  assert.equal(off.s.runwayLights, 0);
  assert.equal(day.s.runwayLights, 0, 'runway lights drawn at noon');
  assert.equal(day.s.airfield, 'Lindunis 18/36');
});

// The first minute (docs/flight.md#the-first-minute): a run that starts where no --pos says opens
// on the start panel (auto: not in a --frames run; --start-panel on shows it there), clear of
// the HUD's panel, with its three buttons; --pos flies at once. Near a runway the pilot's HUD
// hints the approach: on the extended centre line of Lindunis 18, 5 km out on the 3 degree glide
// path, it says so.
test('start-panel: the start panel opens a run with no --pos; the pilot HUD hints the approach near a runway', async (t) => {
  const small = ['--width', '640', '--height', '360', '--view', '1024', '--dt', '0.05'];
  const shown = await runFrames(t, 'start-panel', [...small, '--start-panel', 'on', '--screenshot', path.join(t.out, 'start-panel.png')], 5);
  const auto = await runFrames(t, 'start-panel-auto', small, 5);
  const placed = await runFrames(t, 'start-panel-pos', [...small, '--start-panel', 'on', '--pos', overLand(300).join(',')], 5);
  t.note(`panel: ${shown.startPanel} (buttons ${JSON.stringify(shown.startButtons)}, HUD ${shown.hudLayout} ${shown.hudRect}); ` +
    `auto in --frames: ${auto.startPanel}; with --pos: ${placed.startPanel}`);
  assert.equal(shown.startPanel, true, '--start-panel on shows no panel');
  assert.deepEqual(Object.keys(shown.startButtons).sort(), ['fly', 'place', 'settings']);
  const [hx, hy, hw, hh] = shown.hudRect;
  for (const [name, [x, y]] of Object.entries(shown.startButtons)) {
    assert.ok(x > 0 && x < 640 && y > 0 && y < 360, `the ${name} button is off the view`);
    assert.ok(!(x > hx && x < hx + hw && y > hy && y < hy + hh), `the ${name} button lies over the HUD's panel`);
  }
  assert.equal(auto.startPanel, false, 'a --frames run opens on the start panel (auto)');
  assert.equal(placed.startPanel, false, '--pos opens on the start panel');

  // Lindunis 18's threshold is 900 m north of the runway's middle along its heading, 179 degrees.
  const along = [Math.sin((179 * Math.PI) / 180), -Math.cos((179 * Math.PI) / 180)];
  const out = 5000 + 900;
  const pos = [LINDUNIS.x - along[0] * out, LINDUNIS.elevation + 5000 * Math.tan((3 * Math.PI) / 180), LINDUNIS.z - along[1] * out];
  const approach = await runFrames(t, 'pilot-approach', ['--width', '1280', '--height', '720', '--view', '4096', '--dt', '0.02',
    '--pos', pos.map((v) => v.toFixed(1)).join(','), '--heading', '89', '--screenshot', path.join(t.out, 'pilot-approach.png')], 3);
  t.note(`approach: ${approach.hudLayout}, "${approach.approachRunway}" ${approach.approachDistance.toFixed(0)} m, ` +
    `${approach.approachAboveGlidePath.toFixed(1)} m above the path, ${approach.approachOffCentreline.toFixed(1)} m right, turn ${approach.approachTurnDeg.toFixed(1)} deg`);
  assert.equal(approach.hudLayout, 'pilot');
  assert.equal(approach.approachRunway, 'Lindunis 18');
  assert.ok(Math.abs(approach.approachDistance - 5000) < 30, 'not 5 km from the threshold');
  assert.ok(Math.abs(approach.approachAboveGlidePath) < 10, 'not on the glide path');
  assert.ok(Math.abs(approach.approachOffCentreline) < 10 && Math.abs(approach.approachTurnDeg) < 2, 'not on the centre line');
});

// --runway-start on (docs/airfields.md#the-map): with no --pos the flight starts standing on the
// runway of the airfield nearest the origin, Lindunis's 18, lined up 30 m past its threshold;
// the lever forward rolls it down the runway. --pos still says where a flight starts.
test('runway-start: --runway-start on starts standing on Lindunis\'s runway 18, and the throttle rolls it along', async (t) => {
  const script = path.join(t.out, 'roll.txt');
  fs.writeFileSync(script, '0 press W\n2 release W\n');
  const stood = await runFrames(t, 'runway-start', [...SMALL, '--runway-start', 'on', '--dt', '0.1'], 5);
  const rolled = await runFrames(t, 'runway-roll', [...SMALL, '--runway-start', 'on', '--dt', '0.1', '--script', script], 100);
  const air = await runFrames(t, 'runway-start-pos', [...SMALL, '--runway-start', 'on', '--pos', overLand(300).join(','), '--dt', '0.1'], 5);
  // Lindunis's runway, 1800 m, heads 179 degrees (south: +z): its threshold 870 m north of its middle.
  const threshold = [LINDUNIS.x - 0.0175 * 870, LINDUNIS.z - 0.9998 * 870];
  t.note(`stood at ${stood.position.map((v) => v.toFixed(1))} on ${stood.startRunway}, heading ${stood.headingDeg.toFixed(1)}, ` +
    `${stood.speed.toFixed(2)} m/s; 10 s later ${rolled.speed.toFixed(1)} m/s at ${rolled.position.map((v) => v.toFixed(0))}; ` +
    `with --pos at ${air.position.map((v) => v.toFixed(0))} "${air.startRunway}"`);
  assert.equal(stood.startRunway, 'Lindunis 18/36');
  assert.equal(stood.onGround, true);
  assert.ok(stood.speed < 0.1, 'not standing');
  assert.ok(Math.hypot(stood.position[0] - threshold[0], stood.position[2] - threshold[1]) < 2, 'not at the threshold');
  assert.ok(Math.abs(stood.position[1] - 1.2 - LINDUNIS.elevation) < 0.1, 'not on the runway\'s level');
  assert.ok(Math.abs(stood.headingDeg - 89) < 0.6, `heading ${stood.headingDeg}, not along the runway`);
  assert.equal(rolled.crashed, false);
  assert.ok(rolled.speed > 8, 'the throttle did not roll it');
  assert.ok(rolled.position[2] - stood.position[2] > 40 && Math.abs(rolled.position[0] - threshold[0]) < 5, 'it did not roll down the runway');
  assert.equal(air.startRunway, '', '--pos did not win');
  assert.ok(Math.abs(air.position[1] - 300) < 10, 'not where --pos says');
});

// The map (N; docs/airfields.md#the-map): from over the coast the map shows the world about the
// plane, the sea at the origin blue and the land inland not, with Lindunis and its neighbours
// marked; N again closes it. (The page's test clicks an airfield to start on its runway.)
test('map: N shows the world around the plane with its airfields, and N again closes it', async (t) => {
  const start = [-1000, 600, 2000];
  const open = async (name, script) => {
    const file = path.join(t.out, `${name}.txt`), png = path.join(t.out, `${name}.png`);
    fs.writeFileSync(file, script);
    fs.rmSync(png, { force: true });
    const s = await runFrames(t, name, ['--width', '640', '--height', '360', '--view', '1024', '--msaa', 'off', '--dt', '0.05',
      '--pos', start.join(','), '--heading', '0', '--script', file, '--screenshot', png], 40);
    return { s, image: decodePng(fs.readFileSync(png)) };
  };
  const { s, image } = await open('map', '0.1 press N\n0.15 release N\n');
  const [left, top, side] = s.mapPicture;
  // Where a world point is in the screenshot: the picture is centred where the plane was when it was drawn.
  const colourAt = (x, z) => {
    const px = Math.round(left + side / 2 + ((x - start[0]) / s.mapSpan) * side);
    const py = Math.round(top + side / 2 + ((z - start[2]) / s.mapSpan) * side);
    return meanColour(image, { x0: (px - 2) / image.width, y0: (py - 2) / image.height, x1: (px + 3) / image.width, y1: (py + 3) / image.height });
  };
  const sea = colourAt(4000, 0), land = colourAt(LAND.x - 8000, LAND.z);
  t.note(`map ${s.mapSpan / 1000} km, picture ${side} px at ${left},${top}; ${Object.keys(s.mapFields).length} airfields ` +
    `(${Object.keys(s.mapFields).join(', ')}); the sea east of the origin ${show(sea)}, the land west ${show(land)}`);
  assert.equal(s.mapShown, true, 'N did not open the map');
  assert.equal(s.mapReady, true, 'the map was not drawn in 2 s of frames');
  assert.equal(s.mapSpan, 80000);
  assert.ok(side >= 200 && left >= 0 && top >= 0 && left + side <= 640 && top + side <= 360, `the picture ${s.mapPicture} does not fit the view`);
  const lindunis = s.mapFields['Lindunis 18/36'];
  assert.ok(lindunis, 'Lindunis is not on the map');
  // 4.2 km west and 1.5 km south of the plane.
  assert.ok(Math.abs(lindunis[0] - (left + side / 2 + ((LINDUNIS.x - start[0]) / s.mapSpan) * side)) < 2 &&
            Math.abs(lindunis[1] - (top + side / 2 + ((LINDUNIS.z - start[2]) / s.mapSpan) * side)) < 2, `Lindunis is drawn at ${lindunis}`);
  assert.ok(Object.keys(s.mapFields).length >= 4, 'an 80 km map of the default world has fewer than four airfields');
  assert.ok(sea.b > sea.r + 40, `the sea is not blue on the map: ${show(sea)}`);
  assert.ok(land.b < land.g, `the land is as blue as the sea: ${show(land)}`);
  assert.ok(s.mapTrack >= 1, 'no track recorded');
  const closed = await open('map-closed', '0.1 press N\n0.15 release N\n1 press N\n1.05 release N\n');
  assert.equal(closed.s.mapShown, false, 'N again did not close the map');
  assert.deepEqual(closed.s.mapFields, {});
});

// The heights as a file: no display at all (so no window could open), the PNG's header and its
// samples decoded (the lowest 0, the highest 65535), the JSON beside it, a part of the square
// exported alone the same as the whole there; bad areas are usage errors.
test('heightmap: --export-heightmap writes the area as a 16-bit PNG and its JSON with no window, bad areas exit 2, a missing folder 1', async (t) => {
  const png = path.join(t.out, 'heightmap.png'), json = path.join(t.out, 'heightmap.json');
  const part = path.join(t.out, 'heightmap-part.png'), partJson = path.join(t.out, 'heightmap-part.json');
  for (const file of [png, json, part, partJson]) fs.rmSync(file, { force: true });
  const area = ['--export-area', '1000,2000,512', '--export-cell', '8'];
  const noDisplay = { DISPLAY: '', WAYLAND_DISPLAY: '' };
  const result = await t.run(['--export-heightmap', png, ...area, '--seed', '3', '--erosion', 'on'], noDisplay);
  expectExit(result, 0, 'the export');
  t.note(result.stdout.trim());
  assert.equal(result.stdout.trim().split('\n').length, 1, `not one line on stdout: "${result.stdout.trim()}"`);
  assert.ok(result.stdout.includes(`wrote ${png} (65 x 65 samples`) && result.stdout.includes(json),
    `stdout does not say what was written: "${result.stdout.trim()}"`);

  const bytes = fs.readFileSync(png);
  assert.equal(bytes.toString('latin1', 12, 16), 'IHDR', 'the first chunk is not IHDR');
  const ihdr = { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20), bitDepth: bytes[24], colourType: bytes[25] };
  assert.deepEqual(ihdr, { width: 65, height: 65, bitDepth: 16, colourType: 0 });
  const image = decodeGreyPng16(bytes);  // the IDAT inflated to 65 rows of a filter byte and 130 bytes, filters undone
  const meta = readJson(json);
  t.note(`${json}: ${JSON.stringify(meta)}`);
  const { min, max, ...settings } = meta;
  assert.deepEqual(settings, { x: 1000, z: 2000, size: 512, cell: 8, seed: 3, terrain: 'continents', erosion: true, airfields: true });
  assert.ok(Number.isFinite(min) && max > min, `no height range: ${min} .. ${max} m`);
  let lowest = 65535, highest = 0;
  for (const v of image.samples) {
    lowest = Math.min(lowest, v);
    highest = Math.max(highest, v);
  }
  const distinct = new Set(image.samples).size;
  t.note(`samples ${lowest} .. ${highest} (${distinct} distinct values) for ${min.toFixed(1)} .. ${max.toFixed(1)} m`);
  assert.equal(lowest, 0, 'the lowest sample is not 0 (min)');
  assert.equal(highest, 65535, 'the highest sample is not 65535 (max)');
  assert.ok(distinct > 1000, `only ${distinct} distinct heights in 65 x 65 samples`);

  // A part of the square exported alone, 128 m east and 256 m south of its corner: the same
  // heights at columns 16 on and rows 32 on (columns along x, rows along z), to a step of each.
  expectExit(await t.run(['--export-heightmap', part, '--export-area', '1128,2256,256', '--export-cell', '8',
    '--seed', '3', '--erosion', 'on'], noDisplay), 0, 'the part');
  const partImage = decodeGreyPng16(fs.readFileSync(part));
  const partMeta = readJson(partJson);
  assert.equal(partImage.width, 33);
  const metres = (v, m) => m.min + (v / 65535) * (m.max - m.min);
  const tolerance = (max - min) / 65535 + (partMeta.max - partMeta.min) / 65535;
  let worst = 0;
  for (let r = 0; r < 33; ++r) {
    for (let c = 0; c < 33; ++c) {
      const whole = metres(image.samples[(r + 32) * 65 + c + 16], meta);
      worst = Math.max(worst, Math.abs(whole - metres(partImage.samples[r * 33 + c], partMeta)));
    }
  }
  t.note(`the part alone against the whole: at most ${(worst * 100).toFixed(2)} cm apart (a step: ${(tolerance * 100).toFixed(2)} cm)`);
  assert.ok(worst <= tolerance, `the part differs from the whole by ${worst} m`);

  // Usage errors: one line naming the flag, no usage, nothing written.
  const bad = path.join(t.out, 'bad-heightmap.png');
  fs.rmSync(bad, { force: true });
  for (const [args, flag] of [[['--export-area', '1000,2000,500', '--export-cell', '8'], '--export-area'],
    [['--export-area', '0,0,512', '--export-cell', '0'], '--export-cell'],
    [['--export-area', '0,0,16384', '--export-cell', '1'], '--export-area']]) {
    const r = await t.run(['--export-heightmap', bad, ...args], noDisplay);
    t.note(`${args.join(' ')}: exit ${r.code}, "${r.stderr.trim()}"`);
    expectExit(r, 2, args.join(' '));
    assert.equal(r.stderr.trim().split('\n').length, 1, `not one line on stderr: "${r.stderr.trim()}"`);
    assert.ok(r.stderr.includes(flag), `stderr does not name ${flag}`);
    assert.ok(!fs.existsSync(bad), `${bad} was written`);
  }
  // A folder that is not there: exit 1, naming the file.
  const missing = path.join(t.out, 'no-such-folder', 'heightmap.png');
  const r = await t.run(['--export-heightmap', missing, ...area], noDisplay);
  t.note(`into a missing folder: exit ${r.code}, "${r.stderr.trim()}"`);
  expectExit(r, 1, 'an export into a missing folder');
  assert.ok(r.stderr.includes(missing), `stderr does not name ${missing}`);
  assert.ok(!/wrote/.test(r.stdout), `stdout claims it was written: "${r.stdout.trim()}"`);
});

// Files named on the command line are read only when they are regular files of a sane size: a
// FIFO would block before any window opens, a device such as /dev/zero would be read without end.
const FRAMES_2 = ['--width', '64', '--height', '64', '--view', '1024', '--dt', '0.05', '--frames', '2'];
const makeFifo = (file) => execFileSync('mkfifo', [file]);

test('special-script: a script that is a device, a FIFO or over 16 MiB is a usage error naming it', async (t) => {
  const fifo = path.join(t.out, 'script-pipe.txt');
  const big = path.join(t.out, 'script-big.txt');
  fs.rmSync(fifo, { force: true });
  makeFifo(fifo);
  fs.writeFileSync(big, '');
  fs.truncateSync(big, 17 * 1024 * 1024);  // sparse: costs no disk
  for (const [script, why] of [['/dev/zero', /not a regular file/], [fifo, /not a regular file/], [big, /larger than 16 MiB/]]) {
    const result = await t.run(['--script', script, ...FRAMES_2]);
    t.note(`${script}: exit ${result.code}, "${firstLine(result.stderr)}"`);
    expectExit(result, 2, `--script ${script}`);
    assert.ok(firstLine(result.stderr).includes(script), `stderr's first line does not name ${script}`);
    assert.match(firstLine(result.stderr), why);
  }
  fs.rmSync(big);
  fs.rmSync(fifo);  // nothing that later reads OUT should find a FIFO there
});

/* A run of 20 frames that presses H twice (two saves of the HUD's layout) with these settings; resolves to the run. */
async function pressHTwice(t, name, settings) {
  const script = path.join(t.out, 'press-h-twice.txt');
  fs.writeFileSync(script, '0.1 press H\n0.15 release H\n0.3 press H\n0.35 release H\n');
  const result = await t.run(['--width', '640', '--height', '360', '--msaa', 'off', '--view', '1024', '--dt', String(1 / 30),
    '--settings', settings, '--script', script, '--frames', '20']);
  t.note(`${name}: exit ${result.code}, ${result.stderr.trim() ? `"${result.stderr.trim().split('\n').join(' | ')}"` : 'nothing on stderr'}`);
  expectExit(result, 0, name);
  return result;
}

const warningsNaming = (stderr, file) => stderr.split('\n').filter((line) => /warning/.test(line) && line.includes(file));

test('special-settings: settings that link to a device, a FIFO or a huge file are a warning, the defaults are used and a save leaves them as they are', async (t) => {
  const dir = path.join(t.out, 'special-settings');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir);
  const pipe = path.join(dir, 'pipe');
  makeFifo(pipe);
  const huge = path.join(dir, 'huge.ini');
  fs.writeFileSync(huge, '');
  fs.truncateSync(huge, 2 * 1024 * 1024);
  const readWarning = (result, settings) => {
    const lines = warningsNaming(result.stderr, settings).filter((line) => /cannot read settings file/.test(line));
    assert.equal(lines.length, 1, `not one warning that ${settings} cannot be read`);
    assert.match(lines[0], /defaults/, 'the warning does not say the defaults are used');
  };
  // Through links, as a hostile settings.ini would be. Only the FIFO is saved to: a device
  // (/dev/null) is what a failed fix would replace.
  for (const [target, name] of [['/dev/zero', 'zero'], [huge, 'huge']]) {
    const settings = path.join(dir, `${name}-settings.ini`);
    fs.symlinkSync(target, settings);
    const result = await t.run(['--settings', settings, ...FRAMES_2]);
    t.note(`${name}: exit ${result.code}, "${firstLine(result.stderr)}"`);
    expectExit(result, 0, `--settings linked to ${target}`);
    readWarning(result, settings);
  }
  const settings = path.join(dir, 'fifo-settings.ini');
  fs.symlinkSync(pipe, settings);
  const result = await pressHTwice(t, 'settings-fifo', settings);
  readWarning(result, settings);
  const unsaved = warningsNaming(result.stderr, settings).filter((line) => /not saved/.test(line));
  assert.equal(unsaved.length, 1, `two saves to a FIFO are not one "not saved" warning: ${unsaved.length}`);
  assert.match(unsaved[0], /not a regular file/);
  assert.ok(fs.lstatSync(settings).isSymbolicLink(), `${settings} is no longer a link`);
  assert.ok(fs.lstatSync(pipe).isFIFO(), 'a save replaced the FIFO with a file');
  fs.rmSync(dir, { recursive: true });
});

test('settings-links: a save through a dangling settings link creates its target, links that loop are refused by name', async (t) => {
  const dir = path.join(t.out, 'settings-links');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(path.join(dir, 'config'), { recursive: true });
  fs.mkdirSync(path.join(dir, 'elsewhere'));
  // Relative: read from the link's folder, not the binary's current one.
  const dangling = path.join(dir, 'config', 'settings.ini');
  const real = path.join(dir, 'elsewhere', 'real.ini');
  fs.symlinkSync(path.join('..', 'elsewhere', 'real.ini'), dangling);
  await pressHTwice(t, 'settings-dangling', dangling);
  assert.ok(fs.lstatSync(dangling).isSymbolicLink(), 'the dangling link was replaced by a file');
  assert.ok(fs.existsSync(real), `the link's target ${real} was not created`);
  assert.match(fs.readFileSync(real, 'utf8'), /^hud-layout=/m, 'the target does not hold the HUD layout');

  const loop = path.join(dir, 'loop.ini');
  const other = path.join(dir, 'loop-back.ini');
  fs.symlinkSync('loop-back.ini', loop);
  fs.symlinkSync('loop.ini', other);
  const result = await pressHTwice(t, 'settings-loop', loop);
  const unsaved = warningsNaming(result.stderr, loop).filter((line) => /not saved/.test(line));
  assert.equal(unsaved.length, 1, `not one "not saved" warning naming ${loop}`);
  assert.match(unsaved[0], /loop/);
  assert.ok(fs.lstatSync(loop).isSymbolicLink() && fs.lstatSync(other).isSymbolicLink(), 'a link of the loop was replaced');
});

// Every flight is recorded (core/sim/replay.h): a scripted flight over land (a climb, a dive, a
// turn, a respawn asked for and the boost; 12 steps a frame) written with --record replays
// with --replay to the same state bits half way and at its end, in its own world whatever the
// flags say, and pauses at its end; a damaged or foreign file is a usage error naming what is wrong.
test('replay: a --record run replays with --replay to the same state bits, half way and at the end', async (t) => {
  const script = path.join(t.out, 'replay-flight.txt');
  fs.writeFileSync(script, '0 axis throttle 1\n0 axis pitch 0.3\n3 axis pitch -1\n9 axis pitch 0.2\n9 axis roll 0.5\n' +
    '11 axis roll 0\n12 press R\n12.1 release R\n13 press SHIFT\n');
  const file = path.join(t.out, 'flight.skyr');
  fs.rmSync(file, { force: true });
  const live = [...SMALL, '--hud', 'off', '--pos', overLand(500).join(','), '--heading', String(LAND.heading), '--dt', '0.1',
    '--script', script];
  const half = await runFrames(t, 'replay-live-half', live, 90);
  const whole = await runFrames(t, 'replay-live', [...live, '--record', file], 180);
  const bytes = fs.readFileSync(file);
  t.note(`recorded ${whole.replay.recordedSteps} steps (${whole.simTime} s) in ${bytes.length} bytes; at 9 s ${half.stateHash}, ` +
    `at 18 s ${whole.stateHash} ${showStats(whole)}`);
  assert.equal(whole.replay.recordedSteps, 18 * 120);
  assert.ok(whole.position[1] > 0 && half.stateHash !== whole.stateHash, 'the flight did not fly');
  // Replayed with other flags for the world, which the recording's own replace.
  const replay = [...SMALL, '--hud', 'off', '--dt', '0.1', '--seed', '5', '--terrain', 'classic', '--replay', file];
  const halfAgain = await runFrames(t, 'replay-half', replay, 90);
  const again = await runFrames(t, 'replay-whole', replay, 190);
  t.note(`replayed: at 9 s ${halfAgain.stateHash} (${JSON.stringify(halfAgain.replay)}), at the end ${again.stateHash} ` +
    `(${JSON.stringify(again.replay)}, paused ${again.paused})`);
  assert.equal(halfAgain.seed, 1);
  assert.equal(halfAgain.terrain, 'continents');
  assert.equal(halfAgain.stateHash, half.stateHash, 'the replay differs from the flight half way');
  assert.ok(halfAgain.replay.playing && halfAgain.replay.step === 9 * 120, 'the replay is not where the frames say');
  assert.equal(again.stateHash, whole.stateHash, 'the replay ends in another state than the flight');
  assert.ok(again.replay.ended && !again.replay.playing && again.paused, 'the replay did not pause at its end');
  assert.equal(again.simTime, 18, 'the replay flew on past its end');

  const damaged = path.join(t.out, 'damaged.skyr');
  fs.writeFileSync(damaged, bytes.subarray(0, bytes.length - 20));
  const cut = await t.run([...SMALL, '--frames', '2', '--replay', damaged]);
  expectExit(cut, 2, 'replay-damaged');
  t.note(`cut short: ${firstLine(cut.stderr)}`);
  assert.match(cut.stderr, /damaged\.skyr: the recording is damaged or cut short/);
  const foreign = await t.run([...SMALL, '--frames', '2', '--replay', script]);
  expectExit(foreign, 2, 'replay-foreign');
  assert.match(foreign.stderr, /not a Skyscape flight recording/);
});

test('stop-signals: Ctrl+C (SIGINT) and SIGTERM end a run at its next frame with its stats and screenshot written, exit 130 and 143', async (t) => {
  for (const [signal, code] of [['SIGINT', 130], ['SIGTERM', 143]]) {
    const frames = path.join(t.out, `stopped-${signal}-frames`);
    const stats = path.join(t.out, `stopped-${signal}.json`), shot = path.join(t.out, `stopped-${signal}.png`);
    fs.rmSync(frames, { recursive: true, force: true });
    fs.mkdirSync(frames);
    for (const file of [stats, shot]) fs.rmSync(file, { force: true });
    // No --frames: the run would go on for ever. The signal comes once it has drawn three frames
    // (the frame folder says so); the run's timeout is the safety net.
    const run = t.start([...SMALL, '--dt', '0.05', '--pos', overLand(300).join(','), '--heading', String(LAND.heading),
      '--stats', stats, '--screenshot', shot, '--screenshot-dir', frames]);
    let exited = false;
    run.done.then(() => { exited = true; });
    while (!exited && fs.readdirSync(frames).length < 3) await sleep(100);
    assert.ok(!exited, `${signal}: the run ended before it was signalled`);
    run.child.kill(signal);
    const result = await run.done;
    expectExit(result, code, signal);
    const s = readJson(stats);
    t.note(`${signal}: exit ${result.code} after ${s.frames} frames, stats and screenshot written`);
    assert.ok(s.frames >= 3, `${signal}: the stats say ${s.frames} frames`);
    assert.ok(decodePng(fs.readFileSync(shot)).width === 320, `${signal}: the screenshot is not the 320 px frame`);
  }
});

// ---- The sound -----------------------------------------------------------------------------------

/* A 16-bit PCM WAV's format and its samples, the channels' mean, in [-1, 1). */
function readWav(file) {
  const b = fs.readFileSync(file);
  assert.equal(b.toString('latin1', 0, 4), 'RIFF', `${file} is no WAV`);
  assert.equal(b.toString('latin1', 8, 16), 'WAVEfmt ');
  const format = { pcm: b.readUInt16LE(20), channels: b.readUInt16LE(22), rate: b.readUInt32LE(24), bits: b.readUInt16LE(34) };
  assert.equal(b.toString('latin1', 36, 40), 'data');
  const frames = b.readUInt32LE(40) / (2 * format.channels);
  const mono = new Float64Array(frames);
  let silent = true;
  for (let i = 0; i < frames; ++i) {
    let sum = 0;
    for (let c = 0; c < format.channels; ++c) {
      const v = b.readInt16LE(44 + 2 * (i * format.channels + c));
      if (v !== 0) silent = false;
      sum += v;
    }
    mono[i] = sum / format.channels / 32768;
  }
  return { ...format, mono, silent, bytes: b };
}

const rmsOf = (x) => Math.sqrt(x.reduce((s, v) => s + v * v, 0) / x.length);
/* The power at `hz` (Goertzel's algorithm: one bin of a Fourier transform), per sample. */
function powerAt(x, hz, rate) {
  const w = 2 * Math.cos((2 * Math.PI * hz) / rate);
  let s1 = 0, s2 = 0;
  for (const v of x) {
    const s0 = v + w * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  return (s1 * s1 + s2 * s2 - w * s1 * s2) / x.length;
}
function strongestHz(x, rate, lo, hi, step) {
  let best = lo, bestPower = -1;
  for (let f = lo; f <= hi; f += step) {
    const p = powerAt(x, f, rate);
    if (p > bestPower) [best, bestPower] = [f, p];
  }
  return best;
}

// --audio-out: the flight's sound rendered by OpenAL's loopback device in step with the
// simulation. 4 s at idle then 4 s at full throttle over the sea: the second half is louder and
// the propeller's note higher; a hard pull at idle gives the stall horn's note (1100 Hz,
// core/audio/flight_sound.h); --volume 0 is silence; two runs give the same samples. Then the
// speakers: with none (CI), one warning and the run goes on.
test('sound: --audio-out writes the flight\'s sound: louder and higher with throttle, the stall horn, silence at volume 0, the same twice', async (t) => {
  const common = ['--flight', 'aero', '--pos', '0,1500,0', '--heading', '0', '--width', '160', '--height', '90',
    '--hud', 'off', '--msaa', 'off', '--view', '1024', '--trees', 'off', '--shadows', 'off', '--dt', String(1 / 30)];
  const throttle = path.join(t.out, 'idle-then-full.txt');
  fs.writeFileSync(throttle, '0.0 axis throttle -1\n4.0 axis throttle 1\n');
  const wavs = [];
  for (const run of ['a', 'b']) {
    const wav = path.join(t.out, `throttle-${run}.wav`);
    const s = await runFrames(t, `sound-throttle-${run}`, [...common, '--script', throttle, '--audio-out', wav, '--volume', '100'], 240);
    assert.equal(s.audio, 'recording');
    assert.ok(Math.abs(s.audioSeconds - 8) < 1e-6, `${s.audioSeconds} s of sound for 8 s of flight`);
    wavs.push(readWav(wav));
  }
  const [a, b] = wavs;
  assert.deepEqual({ pcm: a.pcm, channels: a.channels, rate: a.rate, bits: a.bits }, { pcm: 1, channels: 2, rate: 48000, bits: 16 });
  assert.equal(a.mono.length, 8 * 48000);
  assert.ok(a.bytes.equals(b.bytes), 'two runs of the same flight sound different');
  const half = 4 * a.rate;
  const idle = a.mono.subarray(0, half), full = a.mono.subarray(half);
  const louder = 20 * Math.log10(rmsOf(full) / rmsOf(idle));
  const lowHz = strongestHz(idle.subarray(half - a.rate), a.rate, 30, 200, 0.5);
  const highHz = strongestHz(full.subarray(half - a.rate), a.rate, 30, 200, 0.5);
  t.note(`idle rms ${rmsOf(idle).toFixed(4)}, full ${rmsOf(full).toFixed(4)}: ${louder.toFixed(1)} dB louder; ` +
    `the propeller's note ${lowHz} Hz -> ${highHz} Hz`);
  assert.ok(louder >= 3, `full throttle is only ${louder.toFixed(1)} dB louder than idle`);
  assert.ok(highHz > 1.3 * lowHz, `the note went from ${lowHz} to ${highHz} Hz`);

  const pull = path.join(t.out, 'pull.txt');
  fs.writeFileSync(pull, '0.0 axis pitch 1.0\n0.0 axis throttle -1\n');
  const stallWav = path.join(t.out, 'stall.wav');
  const stall = await runFrames(t, 'sound-stall', [...common, '--script', pull, '--audio-out', stallWav, '--volume', '100'], 150);
  assert.equal(stall.stallWarning, true, 'the pull did not reach the stall warning');
  const horn = readWav(stallWav).mono.subarray(4 * 48000);
  const hornHz = strongestHz(horn, 48000, 500, 3000, 5);
  const ratio = powerAt(horn, 1100, 48000) / powerAt(idle.subarray(half - 48000), 1100, 48000);
  t.note(`stalling: the strongest note over 500 Hz is ${hornHz} Hz, ${ratio.toFixed(0)} times idle's power at 1100 Hz`);
  assert.ok(Math.abs(hornHz - 1100) <= 5, `no horn: the strongest note is ${hornHz} Hz`);
  assert.ok(ratio > 100);

  const quietWav = path.join(t.out, 'quiet.wav');
  await runFrames(t, 'sound-quiet', [...common, '--script', throttle, '--audio-out', quietWav, '--volume', '0'], 30);
  const quiet = readWav(quietWav);
  assert.equal(quiet.mono.length, 48000);
  assert.ok(quiet.silent, '--volume 0 is not silence');

  // An automation run leaves the speakers alone unless --volume is given.
  const automation = await t.run([...common, '--frames', '3']);
  expectExit(automation, 0, 'an automation run');
  assert.ok(!/sound/i.test(automation.stderr), `an automation run without --volume spoke of sound: ${automation.stderr}`);
  // The speakers (not there on CI): the run goes on, with at most one word about it.
  const speakers = await t.run([...common, '--frames', '3', '--volume', '50']);
  expectExit(speakers, 0, 'with the speakers asked for');
  const said = speakers.stderr.split('\n').filter((l) => l.startsWith('skyscape:') && /sound/i.test(l));
  t.note(`speakers: ${said.length ? said.join('; ') : 'no warning (a device is here)'}`);
  assert.ok(said.length <= 1, `more than one warning about the sound:\n${said.join('\n')}`);
});

// ---- Runner ------------------------------------------------------------------------------------

runSuite({
  suite: 'desktop',
  script: 'desktop_test',
  options: desktopOptions(),
  defaultOut: path.join(REPO_ROOT, 'build', 'native', 'e2e'),
  logPrefix: 'log',
  ...desktopHooks,
  async setup(options, env) {
    await desktopHooks.setup(options, env);
    console.log(`testing ${options.binary} on Xvfb ${env.xvfb.display}`);
  },
});
