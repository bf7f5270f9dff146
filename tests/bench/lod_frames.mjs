// The far view's frames as drawn (./skyscape.sh bench): the desktop binary, under whatever
// display it is given (the software renderer on a machine with no GPU), paused at a fixed
// camera 300 m up looking east, for view distances from 2 to 100 km with --lod on, and the
// original design's way (--lod off, a 2 km circle of tiles) beside them. Prints draw calls,
// triangles, patches by level, terrain GPU memory and frame ms once the view has loaded, with
// the growth per doubling. Figures only: nothing here is a test.
//   node tests/bench/lod_frames.mjs --binary build/native/src/skyscape [--out DIR]
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
};
const binary = arg('binary', 'build/native/src/skyscape');
const out = arg('out', fs.mkdtempSync(path.join(os.tmpdir(), 'skyscape-lod-frames-')));
fs.mkdirSync(out, { recursive: true });

// Frames until the view has loaded (pendingTiles 0), at most `limit` in steps of `step`.
function run(name, extra) {
  const stats = path.join(out, `${name}.json`);
  for (let frames = 60; frames <= 960; frames *= 2) {
    fs.rmSync(stats, { force: true });
    const r = spawnSync(binary, ['--width', '640', '--height', '360', '--hud', 'off', '--paused', 'on',
      '--pos', '0,300,0', '--heading', '0', '--settings', path.join(out, 'settings.ini'), '--frames', String(frames),
      '--stats', stats, ...extra], { encoding: 'utf8', timeout: 900000 });
    if (r.status !== 0) throw new Error(`${name}: exit ${r.status}\n${r.stderr}`);
    const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
    if (s.pendingTiles === 0) return s;
  }
  throw new Error(`${name}: the view did not finish loading in 960 frames`);
}

const row = (label, s) => console.log(`${label.padStart(14)} ${String(s.drawCalls).padStart(6)} ` +
  `${String(s.triangles).padStart(10)} ${s.terrainMB.toFixed(1).padStart(10)} ${s.recentFrameMs.toFixed(1).padStart(9)}  ` +
  `${(s.patchesPerLevel ?? []).join(' ')}`);

console.log(`renderer: ${run('probe', ['--view', '2048', '--lod', 'off']).renderer}`);
console.log(`${'view'.padStart(14)} ${'draws'.padStart(6)} ${'triangles'.padStart(10)} ${'terrain MB'.padStart(10)} ` +
  `${'frame ms'.padStart(9)}  patches by level (finest first)`);
row('2 km, lod off', run('off-2', ['--view', '2048', '--lod', 'off']));
let last = null;
for (const km of [2, 5, 10, 20, 50, 100]) {
  const s = run(`lod-${km}`, ['--view', String(km * 1000), '--lod', 'on']);
  row(`${km} km`, s);
  if (last) {
    const per = (a, b) => (b / a) ** (1 / Math.log2(km / last.km));
    console.log(`${''.padStart(14)} growth per doubling: triangles x${per(last.s.triangles, s.triangles).toFixed(2)}, ` +
      `frame ms x${per(last.s.recentFrameMs, s.recentFrameMs).toFixed(2)}`);
  }
  last = { km, s };
}
