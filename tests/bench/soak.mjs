// The soak (./skyscape.sh soak): the desktop binary flies 30 simulated minutes at views of 100
// and 30 km in rounds of 5 minutes that climb, dive, boost and switch the world (a script of
// `set` lines), while its resident memory (VmRSS) is sampled twice a second; at the end its stats
// say the terrain's and the trees' memory, and the allocator's heap in use the binary sampled
// itself at each simulated minute (heapMBByMinute). Prints the samples by round, the later half's
// mean and most against the earlier half's (the same flights again), and the heap at each round's
// end, a minute after its last change: a leak grows it from one flight of a world to the next.
// Figures only: nothing here is a test.
//   node tests/bench/soak.mjs --binary build/native/src/skyscape [--out DIR] [--minutes 30] [--dt 1]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
};
const binary = arg('binary', 'build/native/src/skyscape');
const out = arg('out', fs.mkdtempSync(path.join(os.tmpdir(), 'skyscape-soak-')));
const minutes = Number(arg('minutes', '30'));
const dt = Number(arg('dt', '1'));
fs.mkdirSync(out, { recursive: true });

// Five-minute rounds, all alike: a new world (seeds 7 and 8 in turn, so each round flies again
// what the round two before it flew, from the world's start), the view at 100 km, a climb, a
// dive and a pull-out (short pulls: the assist holds each path between them), a boost, and the
// last minute at a 30 km view.
const lines = ['0 press W'];
const seeds = [7, 8];
for (let round = 0, t = 0; t < minutes * 60; ++round, t += 300) {
  lines.push(`${t + 1} set seed ${seeds[round % seeds.length]}`, `${t + 1} set view 100000`,
    `${t + 5} axis pitch 0.3`, `${t + 7} axis pitch 0`, `${t + 100} axis pitch -0.3`, `${t + 103} axis pitch 0`,
    `${t + 140} axis pitch 0.3`, `${t + 143} axis pitch 0`, `${t + 200} press SHIFT`, `${t + 240} set view 30000`,
    `${t + 260} release SHIFT`);
}
const script = path.join(out, 'soak.txt');
fs.writeFileSync(script, `${lines.join('\n')}\n`);
const frames = Math.round((minutes * 60) / dt);
const stats = path.join(out, 'stats.json');
const args = ['--width', '320', '--height', '180', '--hud', 'off', '--pos', '0,1500,0', '--dt', String(dt),
  '--view', '100000', '--script', script, '--frames', String(frames), '--stats', stats, '--settings', path.join(out, 'settings.ini')];
console.log(`soak: ${minutes} simulated minutes in ${frames} frames of ${dt} s, views of 100 and 30 km, a new world every 5 minutes`);

const started = Date.now();
const child = spawn(binary, args, { stdio: ['ignore', 'inherit', 'inherit'] });
const samples = [];  // [seconds since the start, MB]
const rss = () => {
  try {
    const m = /VmRSS:\s+(\d+) kB/.exec(fs.readFileSync(`/proc/${child.pid}/status`, 'utf8'));
    if (m) samples.push([(Date.now() - started) / 1000, Number(m[1]) / 1024]);
  } catch { /* it ended */ }
};
const timer = setInterval(rss, 500);
const code = await new Promise((resolve) => child.on('exit', (c, signal) => resolve(c ?? signal)));
clearInterval(timer);
if (code !== 0) {
  console.error(`soak: the binary exited ${code}`);
  process.exit(1);
}
const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
const wall = (Date.now() - started) / 1000;
const most = (list) => Math.max(...list.map(([, mb]) => mb));
const mean = (list) => list.reduce((a, [, mb]) => a + mb, 0) / list.length;
console.log(`soak: ${wall.toFixed(0)} s, ${samples.length} samples of the RSS; simulated ${s.simTime.toFixed(0)} s, ` +
  `crashed ${s.crashed}, at ${s.position.map((v) => v.toFixed(0)).join(', ')}`);
// The rounds by wall time (alike, they take about as long each).
const rounds = Math.ceil(minutes / 5);
for (let k = 0; k < rounds; ++k) {
  const list = samples.slice(Math.floor((k * samples.length) / rounds), Math.floor(((k + 1) * samples.length) / rounds));
  if (list.length === 0) continue;
  console.log(`  round ${k + 1} (seed ${seeds[k % seeds.length]}): RSS mean ${mean(list).toFixed(1)} MB, most ${most(list).toFixed(1)} MB`);
}
console.log(`  at the end: terrain ${s.terrainMB.toFixed(1)} MB, trees ${s.treeMB.toFixed(1)} MB, ${s.tiles} tiles`);
// A leak takes the memory higher the longer it flies, the same flights again included: the later
// half of the rounds against the earlier (both fly both worlds). Figures only: the samples catch
// the peaks of a world's switch by chance, so the means say more than the mosts.
// The heap at each round's end (its fifth minute, steady at the 30 km view), round against the
// round two before it: the same world, the same flight. Within HEAP_NOISE_MB of each other: no
// growth the flights would show.
const HEAP_NOISE_MB = 2;
const heap = s.heapMBByMinute ?? [];
const ends = [];
for (let k = 0; k < rounds && 5 * (k + 1) <= heap.length; ++k) ends.push(heap[5 * (k + 1) - 1]);
if (ends.length >= 3) {
  const growth = ends.slice(2).map((mb, k) => mb - ends[k]);
  const worst = growth.reduce((w, g) => (Math.abs(g) > Math.abs(w) ? g : w), 0);
  console.log(`soak: the heap in use at each round's end: ${ends.map((mb) => mb.toFixed(1)).join(', ')} MB; against the ` +
    `round before with the same world ${growth.map((g) => (g >= 0 ? '+' : '') + g.toFixed(2)).join(', ')} MB: ` +
    `${Math.abs(worst) <= HEAP_NOISE_MB ? 'no growth' : 'GROWS'} (bound ${HEAP_NOISE_MB} MB)`);
} else {
  console.log(`soak: the heap in use: ${heap.length} minutes sampled, too few rounds to compare`);
}
const half = Math.floor(samples.length / 2);
const [a, b] = [samples.slice(0, half), samples.slice(half)];
const signed = (v) => `${v >= 0 ? '+' : ''}${v.toFixed(1)}`;
console.log(`soak: the later half against the earlier: RSS mean ${mean(b).toFixed(1)} against ${mean(a).toFixed(1)} MB ` +
  `(${signed(mean(b) - mean(a))}), most ${most(b).toFixed(1)} against ${most(a).toFixed(1)} MB (${signed(most(b) - most(a))})`);
