// The far view's frames as drawn (./skyscape.sh bench): the desktop binary, under whatever
// display it is given (the software renderer on a machine with no GPU), paused at a fixed
// camera 300 m up looking east, for view distances from 2 to 100 km with --lod on, and the
// original design's way (--lod off, a 2 km circle of tiles) beside them. Prints draw calls,
// triangles, patches by level, terrain GPU memory and frame ms once the view has loaded, with
// the growth per doubling. Then the fragment cost of the ground's close-up detail (--detail, the
// continents): frame ms with it on and off, from the same low camera over land (cockpit view, 50 m
// up), the two interleaved three times in this one run, as medians and their ratio. The same for
// the air (--air scattering against fog), with the bake of the atmosphere's tables. Figures
// the air (--air scattering against fog), with the bake of the atmosphere's tables, and the sun's
// shadows (--shadows high, low and off: frame ms and the shadow pass's draw calls), and the forests
// (--trees high, low and off over the densest forest: frame ms, trees, triangles, draw calls).
// Everything but their own comparisons runs with --shadows off and --trees off, so its figures
// compare with earlier runs.
// Figures only: nothing here is a test.
//   node tests/bench/lod_frames.mjs --binary build/native/src/skyscape [--out DIR] [--only views,detail,air,shadows,trees]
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
const only = arg('only', null)?.split(',');
const section = (name) => !only || only.includes(name);

// Frames until the view has loaded (pendingTiles 0), from 60 and doubling up to 960.
function run(name, extra, camera = ['--pos', '0,300,0', '--heading', '0']) {
  const stats = path.join(out, `${name}.json`);
  for (let frames = 60; frames <= 960; frames *= 2) {
    fs.rmSync(stats, { force: true });
    const r = spawnSync(binary, ['--width', '640', '--height', '360', '--hud', 'off', '--paused', 'on',
      ...camera, '--settings', path.join(out, 'settings.ini'), '--frames', String(frames),
      '--stats', stats, '--shadows', 'off', '--trees', 'off', ...extra], { encoding: 'utf8', timeout: 900000 });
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
if (section('views')) {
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
}

// The ground's close-up detail: a low pass over a forest of the continents, 50 m up, seen from
// the cockpit at 1280 x 720 (MSAA off, so each pixel runs the fragment shader once) with a 2 km
// view, so that the frame's cost is mostly fragments. Wall-clock frame times swing with whatever
// else the machine runs; the CPU time the process spends (software GL renders on the CPU) does
// much less, so the steady frames' cost is taken from it: CPU seconds of a run of N + 200 frames
// minus those of N frames (N: until the view has loaded), over 200.
const cockpit = path.join(out, 'cockpit.txt');
fs.writeFileSync(cockpit, '0.0 press C\n0.0 release C\n');
const low = ['--terrain', 'continents', '--pos', '-3000,90,3000', '--heading', '180', '--view', '2048', '--lod', 'on',
  '--msaa', 'off', '--width', '1280', '--height', '720', '--script', cockpit];
// User + system CPU seconds of one run of the binary (threads included), from bash's `times`.
function cpuSeconds(args) {
  const r = spawnSync('bash', ['-c', '"$@" >/dev/null 2>&1 || exit 1; times', 'bash', binary, ...args],
    { encoding: 'utf8', timeout: 900000 });
  if (r.status !== 0) throw new Error(`cpu run: exit ${r.status}`);
  const children = r.stdout.trim().split('\n').pop().split(/\s+/);  // "1m2.345s 0m0.678s"
  return children.reduce((sum, t) => { const [, m, sec] = t.match(/(\d+)m([\d.]+)s/); return sum + 60 * m + Number(sec); }, 0);
}
const settings = ['--hud', 'off', '--paused', 'on', '--settings', path.join(out, 'settings.ini'), '--shadows', 'off',
  '--trees', 'off'];
const median = (v) => {
  const sorted = [...v].sort((a, b) => a - b), mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};
const list = (v) => v.map((x) => x.toFixed(1)).join(' ');

/* Steady frames of `camera` + `flags` with `--name` set to each of `values`, interleaved `rounds` times;
   the ratios are against the last value. */
function compare(title, name, values, camera, flags, steadyFrames = 200, rounds = 3) {
  const wall = Object.fromEntries(values.map((v) => [v, []])), cpu = Object.fromEntries(values.map((v) => [v, []]));
  const loadedStats = {};
  for (let round = 0; round < rounds; ++round) {
    for (const value of values) {
      const loaded = run(`${name}-${value}-${round}`, [`--${name}`, value, ...flags], camera);
      loadedStats[value] = loaded;
      wall[value].push(loaded.recentFrameMs);
      const args = [...settings, ...camera, ...flags, `--${name}`, value];
      const steady = cpuSeconds([...args, '--frames', String(loaded.frames + steadyFrames)]) -
        cpuSeconds([...args, '--frames', String(loaded.frames)]);
      cpu[value].push((steady / steadyFrames) * 1000);
    }
  }
  console.log(`${title}:`);
  const base = values[values.length - 1];
  for (const [label, m] of [['CPU ms/frame', cpu], ['wall ms/frame', wall]]) {
    const medians = values.map((v) => median(m[v]));
    console.log(`${label.padStart(14)}  ${values.map((v) => `${v} ${list(m[v])}`).join(', ')}; medians ` +
      `${medians.map((x) => x.toFixed(1)).join(' / ')} = ` +
      `${values.slice(0, -1).map((v) => `x${(median(m[v]) / median(m[base])).toFixed(2)}`).join(', ')} (against ${base})`);
  }
  return loadedStats;
}

if (section('detail')) {
compare('ground detail (continents, 1280x720, cockpit 50 m over a forest, 2 km view, MSAA off)', 'detail', ['on', 'off'],
  low.slice(0, 4), low.slice(4));
}

// The air (--air): the aerial perspective's per-fragment cost against the linear fog, and the
// bake of the atmosphere's tables (a person's clock, from the stats: the atmosphere's own tables
// and the clouds once, then each bake of the sky view, the aerial perspective and the cube map).
if (section('air')) {
const air = compare('air (continents, 1280x720, chase view 800 m up over the plains, 20 km view, MSAA off)', 'air',
  ['scattering', 'fog'], ['--pos', '-3000,800,3000', '--heading', '200'],
  ['--terrain', 'continents', '--view', '20000', '--lod', 'on', '--msaa', 'off', '--width', '1280', '--height', '720']);
const s = air.scattering;
console.log(`air bake: the atmosphere's own tables and the clouds ${s.airSetupMs.toFixed(1)} ms once, then ` +
  `${s.airBakeMs.toFixed(1)} ms a bake (${s.airBakes} in that run)`);
}

// The sun's shadows (--shadows): the range 60 km west of the origin with the sun low behind it
// (the image test's scene), at 960 x 540 and a 30 km view: the shadow pass's draw calls and the
// frame's cost with high, low and off (100 steady frames, two rounds: its runs are long).
if (section('shadows')) {
const shadows = compare('shadows (continents, 960x540, chase view 2200 m up by a range, sun low, 30 km view, MSAA off)',
  'shadows', ['high', 'low', 'off'], ['--pos', '-60000,2200,-16000', '--heading', '287'],
  ['--terrain', 'continents', '--time', '17.4', '--view', '30000', '--lod', 'on', '--msaa', 'off', '--width', '960',
    '--height', '540'], 100, 2);
for (const [quality, s] of Object.entries(shadows)) {
  console.log(`${quality.padStart(14)}  ${s.shadowCascades} cascades, ${s.shadowDrawCalls} shadow draw calls, ` +
    `${s.drawCalls} for the view`);
}
}

// The forests (--trees): 100 m over the densest forest of the default world (seed 1, eroded
// continents, 7 km west of the start), chase view at 960 x 540 with the desktop's shadows (high),
// a 4 km view, 40 steady frames, two rounds (its frames are long on the software renderer): the
// frame's CPU cost with high, low and off (its budget: x1.5 high, x1.25 low), and
// the trees drawn as meshes and as cards, their triangles and draw calls in the view and the
// shadow pass, and the view's draw calls in all (budget: 400 k tree triangles, 10 draw calls).
if (section('trees')) {
const trees = compare('trees (eroded continents, 960x540, chase view 100 m over a forest, 4 km view, shadows high, MSAA off)',
  'trees', ['high', 'low', 'off'], ['--pos', '-7300,302,2100', '--heading', '20'],
  ['--terrain', 'continents', '--erosion', 'on', '--seed', '1', '--shadows', 'high', '--view', '4096', '--lod', 'on',
    '--msaa', 'off', '--width', '960', '--height', '540'], 40, 2);
for (const [quality, s] of Object.entries(trees)) {
  console.log(`${quality.padStart(14)}  trees ${s.treeInstances.mesh} meshes + ${s.treeInstances.card} cards, ` +
    `${s.treeTriangles} tree triangles, ${s.treeDrawCalls} tree draw calls + ${s.treeShadowDrawCalls} in the shadows, ` +
    `${s.drawCalls} draw calls in the view, ${s.triangles} triangles, ${s.treeMB.toFixed(2)} tree MB`);
}
}
