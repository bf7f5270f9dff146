#!/usr/bin/env node
// The README's pictures of the worlds (./skyscape.sh shots): each place in SHOTS rendered by the
// desktop binary (on $DISPLAY: skyscape.sh gives it a virtual one when there is none) and by the
// page (headless Chromium, SwiftShader WebGL2), with the same seed, position, heading and time
// of day, the simulation paused and the HUD off, once the view's terrain is all in.
//
//   node scripts/docs_shots.mjs --binary build/native/src/skyscape --dist build/web/dist [--out docs/worlds]
//     [--only coast,range,...] [--targets desktop,page] [--width 960] [--height 540]
//
// Writes OUT/<place>-desktop.png and OUT/<place>-page.png. Not a test (./skyscape.sh test does
// not run it): the places are chosen for the view, so re-render them when the shading changes.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from '../tests/e2e/browser.mjs';
import { waitForTerrain } from '../tests/e2e/page.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

// The default world (continents) at seed 1, and the original design's (classic). Positions in
// metres (x east, y up, z south), heading in degrees (0 east, 90 south), time in hours.
export const SHOTS = [
  // The east coast near the start: from over the sea, the land to the left, its beach running off
  // to the right, hills inland.
  { name: 'coast', flags: { seed: 1, pos: '-1500,180,6500', heading: 222, time: 16 } },
  // A range 60 km west of the origin, its snowy peak above 3000 m, from the foothills to the south.
  { name: 'range', flags: { seed: 1, pos: '-60000,2200,-16000', heading: 287, time: 15 } },
  // A coastal plain south-west of that range, low hills and the range behind.
  { name: 'plain', flags: { seed: 1, pos: '-70000,250,-16000', heading: 318, time: 15.5 } },
  // Erosion (--erosion on) and without: the range at noon from its southern foothills, and a
  // valley below its flank in the afternoon sun, low over the valley floor.
  { name: 'range-noon', flags: { seed: 1, pos: '-60000,2200,-16000', heading: 287, time: 12, erosion: 'off' } },
  { name: 'range-noon-eroded', flags: { seed: 1, pos: '-60000,2200,-16000', heading: 287, time: 12, erosion: 'on' } },
  { name: 'valley', flags: { seed: 1, pos: '-58000,1500,-19000', heading: 300, time: 17.5, erosion: 'off' } },
  { name: 'valley-eroded', flags: { seed: 1, pos: '-58000,1500,-19000', heading: 300, time: 17.5, erosion: 'on' } },
  // The forests (--trees, on by default): low over the densest forest of the default world, 7 km
  // west of the start, in the afternoon; and over it in the evening sun, the trees' shadows long.
  { name: 'forest', flags: { seed: 1, pos: '-7300,232,2100', heading: 20, time: 15 } },
  { name: 'forest-evening', flags: { seed: 1, pos: '-7300,260,2100', heading: 100, time: 16.9 } },
  // A valley at sunset 62 km west of the start: woods and meadows on the slope of a hill to the
  // left, the trees' shadows on the meadow, the valley's forest ahead and the range behind it.
  { name: 'valley-sunset', flags: { seed: 1, pos: '-61600,470,-22500', heading: 40, time: 17.7, erosion: 'on' } },
  // The original design's hills: the lake east of the origin, snow on the tops.
  // The night (docs/air.md#the-night), over the coast near the start: at 19:00 the dusk's glow
  // in the west; at midnight under a half moon, low in the west-south-west, the moonlit land.
  { name: 'coast-dusk', flags: { seed: 1, pos: '-1500,180,6500', heading: 190, time: 19, moon: 10 } },
  { name: 'coast-night', flags: { seed: 1, pos: '-1500,180,6500', heading: 200, time: 0, moon: 7.4 } },
  { name: 'classic', flags: { terrain: 'classic', seed: 1, pos: '0,150,0', heading: 0, time: 15.5 } },
];
const COMMON = { hud: 'off', paused: 'on' };

function options(argv) {
  const o = { binary: 'build/native/src/skyscape', dist: 'build/web/dist', out: 'docs/worlds', only: null,
    targets: ['desktop', 'page'], width: 960, height: 540 };
  for (let i = 0; i < argv.length; i += 2) {
    const name = argv[i].replace(/^--/, ''), value = argv[i + 1];
    if (!(name in o) || value === undefined) {
      console.error(`docs_shots: bad argument '${argv[i]}'\nusage: node scripts/docs_shots.mjs [--binary FILE] ` +
        '[--dist DIR] [--out DIR] [--only a,b] [--targets desktop,page] [--width W] [--height H]');
      process.exit(2);
    }
    o[name] = name === 'width' || name === 'height' ? Number(value) : ['only', 'targets'].includes(name) ? value.split(',') : value;
  }
  for (const key of ['binary', 'dist', 'out']) o[key] = path.resolve(ROOT, o[key]);
  return o;
}

const flagList = (flags) => Object.entries({ ...COMMON, ...flags }).flatMap(([k, v]) => [`--${k}`, String(v)]);

/* The desktop binary's picture: 60 frames, doubled until the last one had every wanted tile. */
function renderDesktop(o, shot, file, scratch) {
  const stats = path.join(scratch, `${shot.name}.json`);
  for (let frames = 60; frames <= 1920; frames *= 2) {
    fs.rmSync(stats, { force: true });
    const r = spawnSync(o.binary, [...flagList(shot.flags), '--width', String(o.width), '--height', String(o.height),
      '--settings', path.join(scratch, 'settings.ini'), '--frames', String(frames), '--screenshot', file,
      '--stats', stats], { encoding: 'utf8', timeout: 1800000 });
    if (r.status !== 0) throw new Error(`${shot.name}: the desktop binary exited ${r.status ?? r.signal}\n${r.stderr}`);
    const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
    if (s.pendingTiles === 0) return s;
  }
  throw new Error(`${shot.name}: the desktop view had not loaded after 1920 frames`);
}

/* The page's picture, once its terrain is in and drawn. */
async function renderPage(o, browser, url, shot, file) {
  const context = await browser.newContext({ viewport: { width: o.width, height: o.height }, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    const query = new URLSearchParams(Object.entries({ ...COMMON, ...shot.flags }).map(([k, v]) => [k, String(v)]));
    await page.goto(`${url}?${query}`);
    const s = await waitForTerrain(page, 1800000);
    // The page's own buttons are not the world (the CSP allows no inline style tag, but the CSSOM).
    await page.evaluate(() => { document.getElementById('toolbar').style.display = 'none'; });
    await waitForTerrain(page, 1800000);  // a frame drawn after the style, for certain
    await page.screenshot({ path: file });
    if (errors.length) throw new Error(`${shot.name}: the page reported errors:\n  ${errors.join('\n  ')}`);
    return s;
  } finally {
    await context.close();
  }
}

async function main() {
  const o = options(process.argv.slice(2));
  const shots = SHOTS.filter((s) => !o.only || o.only.includes(s.name));
  if (shots.length === 0) throw new Error(`no place named ${o.only.join(', ')}: ${SHOTS.map((s) => s.name).join(', ')}`);
  if (o.targets.includes('desktop') && !process.env.DISPLAY) throw new Error('no DISPLAY for the desktop binary (./skyscape.sh shots starts a virtual one)');
  fs.mkdirSync(o.out, { recursive: true });
  const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'skyscape-shots-'));
  const { startServer } = await import('../web/serve.mjs');
  const server = await startServer({ dir: o.dist, port: 0, isolation: true });
  const browser = await launchChromium();
  try {
    for (const shot of shots) {
      const desktop = path.join(o.out, `${shot.name}-desktop.png`), page = path.join(o.out, `${shot.name}-page.png`);
      if (o.targets.includes('desktop')) {
        const d = renderDesktop(o, shot, desktop, scratch);
        console.log(`${path.relative(ROOT, desktop)}: ${d.tiles} tiles after ${d.frames} frames, ground ${d.groundHeight.toFixed(0)} m`);
      }
      if (o.targets.includes('page')) {
        const p = await renderPage(o, browser, server.url, shot, page);
        console.log(`${path.relative(ROOT, page)}: ${p.tiles} tiles after ${p.frames} frames`);
      }
    }
  } finally {
    await browser.close();
    await server.close();
    fs.rmSync(scratch, { recursive: true, force: true });
  }
}

main().catch((error) => {
  console.error(`docs_shots: ${error.message}`);
  process.exit(1);
});
