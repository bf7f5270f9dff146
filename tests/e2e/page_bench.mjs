#!/usr/bin/env node
// What the Skyscape page costs a visitor: its download size against the budget, and the time
// from navigation to the first drawn frame in headless Chromium (SwiftShader) on 127.0.0.1.
//
//   node tests/e2e/page_bench.mjs --dist build/web/dist [--loads 3] [--timeout SECONDS]
//
// Sizes: every file in DIST, as stored and gzip-compressed (level 9). A DIST may hold more than
// one build of the program (skyscape.js + .wasm, and skyscape-mt.js + .wasm + .worker.js for
// cross-origin isolated pages); a visitor downloads the shared files and one of them, so that
// sum, for each build, is held against the budget of 1 MB / 400 kB (1 kB = 1024 bytes here). Times: the page's own performance marks
// (skyscape:wasm-downloaded, skyscape:runtime-initialized, skyscape:first-frame), each measured
// from navigation start in a fresh browser context (nothing cached), median of the loads.
// Figures only: the times are not checked (software WebGL on a shared machine), and the size
// line says OVER BUDGET rather than failing. Exit 1 only if a load did not reach a first frame
// (within --timeout, default 300 s x SKYSCAPE_E2E_TIMEOUT_SCALE: a safety net). Then the frame's
// cost of the sun's shadows in the page (off, low: the page's auto, and high), of the forests (the
// same three), and the erosion filter's cost to the default view (?erosion=off against on).
// As a module: pageSize(dist) and PAGE_BUDGET, also used by the page test.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';
import { folderWith, runProgram, timeoutOption } from './runner.mjs';

export const PAGE_BUDGET = { raw: 1024 * 1024, gzip: 400 * 1024 };

/* The files one build of the program consists of, given its .wasm. */
const buildFiles = (wasm) => ['.wasm', '.js', '.worker.js'].map((ext) => wasm.replace(/\.wasm$/, ext));

/*
 * Sizes in bytes, as stored (raw) and gzipped, of every file directly in dist ({ raw, gzip, files:
 * [{ name, raw, gzip }] }) and of each download a visitor may get (downloads: [{ build, raw,
 * gzip }]): the files of no build plus those of one build.
 */
export function pageSize(dist) {
  const files = [];
  for (const name of fs.readdirSync(dist).sort()) {
    const file = path.join(dist, name);
    if (!fs.statSync(file).isFile()) continue;
    const bytes = fs.readFileSync(file);
    files.push({ name, raw: bytes.length, gzip: zlib.gzipSync(bytes, { level: 9 }).length });
  }
  const sum = (list, key) => list.reduce((total, f) => total + f[key], 0);
  const builds = files.filter((f) => f.name.endsWith('.wasm')).map((f) => f.name);
  const inBuild = new Set(builds.flatMap(buildFiles));
  const shared = files.filter((f) => !inBuild.has(f.name));
  const downloads = builds.map((wasm) => {
    const own = new Set(buildFiles(wasm));
    const list = [...shared, ...files.filter((f) => own.has(f.name))];
    return { build: wasm.replace(/\.wasm$/, ''), raw: sum(list, 'raw'), gzip: sum(list, 'gzip') };
  });
  return { raw: sum(files, 'raw'), gzip: sum(files, 'gzip'), files, downloads };
}

export const fitsBudget = (d) => d.raw <= PAGE_BUDGET.raw && d.gzip <= PAGE_BUDGET.gzip;

export const kB = (bytes) => `${(bytes / 1024).toFixed(1)} kB`;

const VIEWPORT = { width: 1280, height: 720 };
const MARKS = ['skyscape:wasm-downloaded', 'skyscape:runtime-initialized', 'skyscape:first-frame'];

const OPTIONS = [
  folderWith('dist', ['index.html']),
  { name: 'loads', kind: 'number', value: 'N', default: 3, check: (n) => Number.isInteger(n) && n > 0,
    message: '--loads expects a whole number > 0' },
  timeoutOption(300, 'each load'),
];

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

/* One cold load: the performance marks' times in ms from navigation start. */
async function timeLoad(browser, url, timeoutMs, query = '') {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  context.setDefaultTimeout(timeoutMs);  // navigation included, instead of Playwright's 30 s
  try {
    const page = await context.newPage();
    await page.goto(`${url}${query}`);
    await page.waitForFunction(() => performance.getEntriesByName('skyscape:first-frame').length > 0 ||
      document.body.dataset.state === 'error', null, { timeout: timeoutMs, polling: 50 });
    const marks = await page.evaluate((names) => {
      if (document.body.dataset.state === 'error') {
        throw new Error(`the page stopped: ${document.getElementById('error').innerText}`);
      }
      const times = Object.fromEntries(names.map((m) => [m, performance.getEntriesByName(m)[0]?.startTime ?? NaN]));
      const wasm = performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname.split('/').pop())
        .filter((name) => name.endsWith('.wasm'));
      return { ...times, wasm: wasm.join(', ') };
    }, MARKS);
    // Then the default view whole, coarse patches standing in where finer ones are not built yet.
    await page.waitForFunction(() => Module.skyscapeStats().coveredFrame > 0, null, { timeout: timeoutMs, polling: 50 });
    const s = await page.evaluate(() => Module.skyscapeStats());
    return { ...marks, coveredSeconds: s.coveredSeconds, coveredFrame: s.coveredFrame };
  } finally {
    await context.close();
  }
}

// The sun's shadows in the page: the range 60 km west of the origin with the sun low behind it
// (the image test's scene), paused, at 1280 x 720, the page's frame time (about the last second,
// from its stats) once the view has loaded and 60 more frames are drawn, with ?shadows=off, low
// (the page's auto) and high, interleaved twice. Wall-clock figures on software WebGL.
const SHADOW_SCENE = 'terrain=continents&seed=1&pos=-60000,2200,-16000&heading=287&time=17.4&view=30000&paused=on&hud=off&msaa=off&trees=off';
const SHADOW_QUALITIES = ['off', 'low', 'high'];

// The forests in the page: 100 m over the densest forest of the default world, paused, 4 km view,
// the page's shadows (low), with ?trees=off, low (the page's auto) and high, interleaved twice.
const FOREST_SCENE = 'terrain=continents&erosion=on&seed=1&pos=-7300,302,2100&heading=20&view=4096&paused=on&hud=off&msaa=off';
const TREE_QUALITIES = ['off', 'low', 'high'];

async function sceneFrame(browser, url, query, timeoutMs) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  context.setDefaultTimeout(timeoutMs);
  try {
    const page = await context.newPage();
    await page.goto(`${url}?${query}`);
    await page.waitForFunction(() => {
      try {
        const s = Module.skyscapeStats();
        return s.frames > 5 && s.pendingTiles === 0;
      } catch {
        return false;  // the runtime is not up yet
      }
    }, null, { timeout: timeoutMs, polling: 100 });
    const start = await page.evaluate(() => Module.skyscapeStats().frames);
    await page.waitForFunction((n) => Module.skyscapeStats().frames >= n, start + 60, { timeout: timeoutMs, polling: 100 });
    return await page.evaluate(() => Module.skyscapeStats());
  } finally {
    await context.close();
  }
}

async function main(options, signal, rig) {
  const size = pageSize(options.dist);
  console.log(`page files: ${size.files.map((f) => `${f.name} ${kB(f.raw)} (${kB(f.gzip)} gz)`).join(', ')}`);
  console.log(`all files in ${path.relative(process.cwd(), options.dist) || '.'}: ${kB(size.raw)} uncompressed, ${kB(size.gzip)} gzipped`);
  const percent = (part, whole) => `${(100 * part / whole).toFixed(0)} %`;
  for (const d of size.downloads) {
    console.log(`page size with ${d.build}: ${kB(d.raw)} uncompressed, ${kB(d.gzip)} gzipped; ` +
      `budget ${kB(PAGE_BUDGET.raw)} / ${kB(PAGE_BUDGET.gzip)}: ${fitsBudget(d) ? 'fits' : 'OVER BUDGET'} ` +
      `(${percent(d.raw, PAGE_BUDGET.raw)} / ${percent(d.gzip, PAGE_BUDGET.gzip)} of it)`);
  }

  // Imported here, so that pageSize() works without playwright-core installed.
  const { closePageRig, startPageRig } = await import('./browser.mjs');
  let rc = 0;
  try {
    await startPageRig(options.dist, {}, rig);
    const loads = [];
    for (let i = 0; i < options.loads && !signal.interrupted; ++i) {
      const marks = await timeLoad(rig.browser, rig.isolated.url, options.timeout * 1000);
      loads.push(marks);
      console.log(`load ${i + 1}: first frame at ${marks['skyscape:first-frame'].toFixed(0)} ms ` +
        `(wasm downloaded at ${marks['skyscape:wasm-downloaded'].toFixed(0)} ms, ` +
        `runtime initialised at ${marks['skyscape:runtime-initialized'].toFixed(0)} ms; loaded ${marks.wasm}); ` +
        `the whole view, at some level, ${(marks.coveredSeconds * 1000).toFixed(0)} ms after the world began (frame ${marks.coveredFrame})`);
    }
    const med = (mark) => median(loads.map((l) => l[mark])).toFixed(0);
    console.log(`time to first frame: median ${med('skyscape:first-frame')} ms of ${loads.length} loads ` +
      `(wasm downloaded at ${med('skyscape:wasm-downloaded')} ms, runtime initialised at ${med('skyscape:runtime-initialized')} ms; ` +
      `the default view whole ${(median(loads.map((l) => l.coveredSeconds)) * 1000).toFixed(0)} ms after the world began) ` +
      `in headless Chromium ${rig.browser.version()}, software WebGL (SwiftShader), ${VIEWPORT.width}x${VIEWPORT.height}, 127.0.0.1`);

    // The erosion filter's cost to the first view: the default view whole with ?erosion=off and
    // on, interleaved loads, the medians and their ratio.
    const covered = { off: [], on: [] };
    for (let i = 0; i < options.loads && !signal.interrupted; ++i) {
      for (const e of ['off', 'on']) {
        covered[e].push((await timeLoad(rig.browser, rig.isolated.url, options.timeout * 1000, `?erosion=${e}`)).coveredSeconds);
      }
    }
    const coveredMs = (e) => median(covered[e]) * 1000;
    console.log(`erosion and the first view: the default view whole ${coveredMs('off').toFixed(0)} ms after the world began ` +
      `with ?erosion=off, ${coveredMs('on').toFixed(0)} ms with ?erosion=on (x${(coveredMs('on') / coveredMs('off')).toFixed(2)}; ` +
      `medians of ${covered.off.length} loads each: off ${covered.off.map((s) => (s * 1000).toFixed(0)).join(' ')}, ` +
      `on ${covered.on.map((s) => (s * 1000).toFixed(0)).join(' ')})`);

    const frames = Object.fromEntries(SHADOW_QUALITIES.map((q) => [q, []]));
    const last = {};
    for (let round = 0; round < 2 && !signal.interrupted; ++round) {
      for (const q of SHADOW_QUALITIES) {
        last[q] = await sceneFrame(rig.browser, rig.isolated.url, `${SHADOW_SCENE}&shadows=${q}`, options.timeout * 1000);
        frames[q].push(last[q].recentFrameMs);
      }
    }
    const base = median(frames.off);
    console.log(`shadows in the page (the range, sun low, 30 km view, ${VIEWPORT.width}x${VIEWPORT.height}, paused): frame ms ` +
      SHADOW_QUALITIES.map((q) => `${q} ${frames[q].map((x) => x.toFixed(1)).join(' ')} (median ${median(frames[q]).toFixed(1)}, ` +
        `x${(median(frames[q]) / base).toFixed(2)}; ${last[q].shadowCascades} cascades, ${last[q].shadowDrawCalls} shadow draw calls)`)
        .join(', '));

    const treeFrames = Object.fromEntries(TREE_QUALITIES.map((q) => [q, []]));
    const lastTrees = {};
    for (let round = 0; round < 2 && !signal.interrupted; ++round) {
      for (const q of TREE_QUALITIES) {
        lastTrees[q] = await sceneFrame(rig.browser, rig.isolated.url, `${FOREST_SCENE}&trees=${q}`, options.timeout * 1000);
        treeFrames[q].push(lastTrees[q].recentFrameMs);
      }
    }
    const treeBase = median(treeFrames.off);
    console.log(`trees in the page (100 m over a forest, 4 km view, ${VIEWPORT.width}x${VIEWPORT.height}, paused): frame ms ` +
      TREE_QUALITIES.map((q) => `${q} ${treeFrames[q].map((x) => x.toFixed(1)).join(' ')} (median ${median(treeFrames[q]).toFixed(1)}, ` +
        `x${(median(treeFrames[q]) / treeBase).toFixed(2)}; ${lastTrees[q].treeInstances.mesh} meshes, ` +
        `${lastTrees[q].treeInstances.card} cards, ${lastTrees[q].treeTriangles} tree triangles, ${lastTrees[q].drawCalls} draw calls)`)
        .join(', '));
  } catch (e) {
    console.error(`page_bench: ${String(e.message || e).split('Call log:')[0].trim()}`);
    rc = 1;
  } finally {
    await closePageRig(rig);
  }
  return rc;
}

if (process.argv[1] && fs.realpathSync(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const rig = {};
  runProgram({
    script: 'page_bench',
    options: OPTIONS,
    main: (options, signal) => main(options, signal, rig),
    onInterrupt: () => rig.browser?.close().catch(() => {}),  // ends the load under way
  });
}
