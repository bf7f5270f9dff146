// The soak (./skyscape.sh soak): the desktop binary flies 30 simulated minutes at a 100 km view,
// climbing, diving, boosting and switching the world and the view distance every few minutes
// (a script of `set` lines), while its resident memory (VmRSS) is sampled; at the end its stats
// say the terrain's and the trees' memory. Prints the samples by thirds of the flight and whether,
// after the first round, the later half stayed within the earlier half's bound. Figures only: nothing here is a test.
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

// Five-minute rounds: a climb, a dive and a pull-out (short pulls: the assist holds each path
// between them), then a boost; a new seed and view each round. About 20 km a round.
const lines = ['0 press W'];
const views = [100000, 30000, 100000, 8192, 100000, 50000];
for (let round = 0, t = 0; t < minutes * 60; ++round, t += 300) {
  lines.push(`${t + 1} set seed ${round + 1}`, `${t + 1} set view ${views[round % views.length]}`,
    `${t + 5} axis pitch 0.3`, `${t + 7} axis pitch 0`, `${t + 100} axis pitch -0.3`, `${t + 103} axis pitch 0`,
    `${t + 140} axis pitch 0.3`, `${t + 143} axis pitch 0`, `${t + 200} press SHIFT`, `${t + 260} release SHIFT`);
}
const script = path.join(out, 'soak.txt');
fs.writeFileSync(script, `${lines.join('\n')}\n`);
const frames = Math.round((minutes * 60) / dt);
const stats = path.join(out, 'stats.json');
const args = ['--width', '320', '--height', '180', '--hud', 'off', '--pos', '0,1500,0', '--dt', String(dt),
  '--view', '100000', '--script', script, '--frames', String(frames), '--stats', stats, '--settings', path.join(out, 'settings.ini')];
console.log(`soak: ${minutes} simulated minutes in ${frames} frames of ${dt} s, the view 8-100 km, a new world every 5 minutes`);

const started = Date.now();
const child = spawn(binary, args, { stdio: ['ignore', 'inherit', 'inherit'] });
const samples = [];  // [seconds since the start, MB]
const rss = () => {
  try {
    const m = /VmRSS:\s+(\d+) kB/.exec(fs.readFileSync(`/proc/${child.pid}/status`, 'utf8'));
    if (m) samples.push([(Date.now() - started) / 1000, Number(m[1]) / 1024]);
  } catch { /* it ended */ }
};
const timer = setInterval(rss, 2000);
const code = await new Promise((resolve) => child.on('exit', (c, signal) => resolve(c ?? signal)));
clearInterval(timer);
if (code !== 0) {
  console.error(`soak: the binary exited ${code}`);
  process.exit(1);
}
const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
const thirds = [0, 1, 2].map((k) => samples.slice(Math.floor((k * samples.length) / 3), Math.floor(((k + 1) * samples.length) / 3)));
const most = (list) => Math.max(...list.map(([, mb]) => mb));
const mean = (list) => list.reduce((a, [, mb]) => a + mb, 0) / list.length;
console.log(`soak: ${((Date.now() - started) / 1000).toFixed(0)} s, ${samples.length} samples of the RSS; simulated ${s.simTime.toFixed(0)} s, ` +
  `crashed ${s.crashed}, at ${s.position.map((v) => v.toFixed(0)).join(', ')}`);
thirds.forEach((list, k) => console.log(`  third ${k + 1}: RSS mean ${mean(list).toFixed(1)} MB, most ${most(list).toFixed(1)} MB`));
console.log(`  at the end: terrain ${s.terrainMB.toFixed(1)} MB, trees ${s.treeMB.toFixed(1)} MB, ${s.tiles} tiles`);
// The first round (5 simulated minutes, about that share of the samples) fills the caches; after it
// the later half of the flight must stay within the earlier half's most.
const rest = samples.slice(Math.ceil(samples.length * Math.min(5 / minutes, 0.5)));
const earlier = rest.slice(0, Math.floor(rest.length / 2)), later = rest.slice(Math.floor(rest.length / 2));
const bound = most(earlier) * 1.1 + 16;
console.log(`soak: after the first round, the later half's most ${most(later).toFixed(1)} MB against the earlier half's ` +
  `${most(earlier).toFixed(1)} MB (bound ${bound.toFixed(1)}: 1.1x + 16 MB): ${most(later) <= bound ? 'bounded' : 'GROWING'}`);
