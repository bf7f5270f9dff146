#!/usr/bin/env node
// Image tests of the look, on both targets: the same still scenes (fixed seed, position,
// heading and time of day, simulation paused, HUD and MSAA off) rendered by the desktop binary
// (Xvfb, Mesa llvmpipe) and by the page (headless Chromium, SwiftShader). Each picture is checked
// for what a person sees, and the two targets' pictures are compared with each other.
//
//   node tests/e2e/image_test.mjs --binary build/native/src/skyscape --dist build/web/dist [--out DIR]
//     [--timeout SECONDS] [--only overview,glint,...]
//
// A picture is taken once the scene's terrain is all in, however long the machine takes to build
// it (--timeout, default 600 s x SKYSCAPE_E2E_TIMEOUT_SCALE, is only a safety net). Last line:
// "image e2e: N passed, M failed".
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { closePageRig, startPageRig } from './browser.mjs';
import { desktopHooks, desktopOptions, runUntilLoaded } from './desktop.mjs';
import { colourDistance, decodePng, luminance, meanColour, show } from './image.mjs';
import { assertNoErrors, openPage, waitForTerrain } from './page.mjs';
import { folderWith, REPO_ROOT, runSuite, test } from './runner.mjs';

const WIDTH = 640, HEIGHT = 360;
// The scenes are the classic world's (its lake, its snow above 50 m), which stays as it was.
const COMMON = { terrain: 'classic', hud: 'off', msaa: 'off', paused: 'on', view: 1536 };
// The two targets run different GL stacks (llvmpipe vs SwiftShader through ANGLE): the same
// scene, camera and colours, but not the same rasteriser. Mean absolute difference per channel
// (0-255) must stay under this, and few pixels may differ a lot.
const MAX_MEAN_DIFFERENCE = 10;
const MAX_FAR_OFF_PIXELS = 0.05;  // fraction of pixels differing by more than 96 (sum of channels)

const SCENES = [
  // Over the coast east of the origin: a lake ahead, snow on the peaks behind it, afternoon sun.
  { name: 'overview', flags: { seed: 1, pos: '0,150,0', heading: 0, time: 15.5 }, check: checkOverview },
  // A diagonal heading: the sky is looked up between two cube faces (once broken in SwiftShader).
  { name: 'diagonal', flags: { seed: 1, pos: '-200,140,60', heading: 45, time: 15.5 }, check: checkDiagonal },
  // Low over water looking west into a low sun: the sun's glint on the water.
  { name: 'glint', flags: { seed: 1, pos: '1400,25,0', heading: 180, time: 17 }, check: checkGlint },
];

// ---- What a person sees -----------------------------------------------------------------------

const region = (x0, y0, x1, y1) => ({ x0, y0, x1, y1 });

function pixel(image, x, y) {
  const i = (y * image.width + x) * image.channels;
  return { r: image.pixels[i], g: image.pixels[i + 1], b: image.pixels[i + 2] };
}

/* Counts pixels of a region (fractions of the image) for which `test` holds. */
function countPixels(image, { x0, y0, x1, y1 }, test) {
  let n = 0;
  for (let y = Math.floor(y0 * image.height); y < Math.ceil(y1 * image.height); ++y) {
    for (let x = Math.floor(x0 * image.width); x < Math.ceil(x1 * image.width); ++x) n += test(pixel(image, x, y));
  }
  return n;
}

const isWater = (p) => p.b > p.r + 25 && p.b > 60 && p.b < 200 && p.g < p.b;
const isSnow = (p) => p.r > 200 && p.g > 200 && p.b > 200;

function checkSkyAndGround(image, t) {
  const sky = meanColour(image, region(0.0, 0.0, 1.0, 0.08));
  const ground = meanColour(image, region(0.0, 0.8, 1.0, 1.0));
  t.note(`sky ${show(sky)}, ground ${show(ground)}`);
  assert.ok(colourDistance(sky, ground) > 60, `the bottom rows ${show(ground)} look like the sky ${show(sky)}`);
  return { sky, ground };
}

function checkOverview(image, t) {
  const { sky } = checkSkyAndGround(image, t);
  assert.ok(sky.b > sky.r && sky.b > 150, `the top rows are not a blue afternoon sky: ${show(sky)}`);
  const below = region(0.0, 0.5, 1.0, 1.0);
  const water = countPixels(image, below, isWater), snow = countPixels(image, below, isSnow);
  const total = WIDTH * HEIGHT / 2;
  t.note(`below the horizon: ${(100 * water / total).toFixed(1)} % water, ${(100 * snow / total).toFixed(1)} % snow`);
  assert.ok(water > total * 0.02, 'no water below the horizon');
  assert.ok(snow > total * 0.002, 'no snow below the horizon');
  // Fog: terrain just below the horizon is nearer the sky's horizon colour than terrain near the bottom.
  const horizon = meanColour(image, region(0.0, 0.40, 1.0, 0.44));
  const far = meanColour(image, region(0.0, 0.52, 1.0, 0.58));
  const near = meanColour(image, region(0.0, 0.9, 1.0, 1.0));
  t.note(`horizon sky ${show(horizon)}, far ground ${show(far)}, near ground ${show(near)}`);
  assert.ok(colourDistance(far, horizon) < colourDistance(near, horizon),
    'the far ground is not foggier (nearer the horizon colour) than the near ground');
}

function checkDiagonal(image, t) {
  const { sky } = checkSkyAndGround(image, t);
  // Both halves of the sky are the same blue sky (no face drawn flat or missing).
  const left = meanColour(image, region(0.0, 0.0, 0.45, 0.3)), right = meanColour(image, region(0.55, 0.0, 1.0, 0.3));
  t.note(`sky left ${show(left)}, right ${show(right)}`);
  assert.ok(sky.b > sky.r && sky.b > 150, `the top rows are not a blue sky: ${show(sky)}`);
  assert.ok(colourDistance(left, right) < 60, 'the two halves of the sky differ: a cube face is drawn wrong');
}

function checkGlint(image, t) {
  checkSkyAndGround(image, t);
  // The glint: near-white pixels on the water below the horizon, around the sun's bearing.
  const glint = countPixels(image, region(0.2, 0.5, 0.8, 0.8), (p) => luminance(p) > 195 && p.b > 150);
  t.note(`${glint} glint pixels below the horizon`);
  assert.ok(glint >= 20, `no sun glint on the water (${glint} bright pixels below the horizon)`);
}

/* Mean absolute difference per channel, and the fraction of pixels far apart. */
function compareImages(a, b) {
  assert.equal(a.width, b.width);
  assert.equal(a.height, b.height);
  let sum = 0, far = 0;
  for (let y = 0; y < a.height; ++y) {
    for (let x = 0; x < a.width; ++x) {
      const p = pixel(a, x, y), q = pixel(b, x, y);
      const d = colourDistance(p, q);
      sum += d;
      far += d > 96;
    }
  }
  const n = a.width * a.height;
  return { mean: sum / n / 3, farFraction: far / n };
}

// ---- Rendering on each target -------------------------------------------------------------------

const flagList = (flags) => Object.entries({ ...COMMON, ...flags }).flatMap(([k, v]) => [`--${k}`, String(v)]);

/* The desktop binary's picture, once the terrain is in (60 frames, or more where it is not yet). */
async function renderDesktop(t, scene) {
  const png = path.join(t.out, `desktop-${scene.name}.png`);
  fs.rmSync(png, { force: true });
  const args = [...flagList(scene.flags), '--width', String(WIDTH), '--height', String(HEIGHT), '--screenshot', png];
  const s = await runUntilLoaded(t, `desktop-${scene.name}`, args, 60);
  t.note(`desktop: ${s.tiles} tiles, all in by frame ${s.frames}`);
  return decodePng(fs.readFileSync(png));
}

/* The page's picture, once the terrain is in and drawn. */
async function renderPage(t, scene) {
  const { page, errors } = await t.open({ options: { viewport: { width: WIDTH, height: HEIGHT } } });
  const query = new URLSearchParams(Object.entries({ ...COMMON, ...scene.flags }).map(([k, v]) => [k, String(v)]));
  await page.goto(`${t.url}?${query}`);
  const s = await waitForTerrain(page, t.options.timeout * 1000);
  t.note(`page: ${s.tiles} tiles, all in by frame ${s.frames - 2}`);
  const png = await page.screenshot();
  fs.writeFileSync(path.join(t.out, `page-${scene.name}.png`), png);
  assertNoErrors(errors);
  return decodePng(png);
}

// ---- Tests ----------------------------------------------------------------------------------------

for (const scene of SCENES) {
  let desktop = null, page = null;
  test(`${scene.name}: desktop`, async (t) => {
    desktop = await renderDesktop(t, scene);
    scene.check(desktop, t);
  });
  test(`${scene.name}: page`, async (t) => {
    page = await renderPage(t, scene);
    scene.check(page, t);
  });
  test(`${scene.name}: desktop and page match`, async (t) => {
    assert.ok(desktop && page, 'a target did not render');
    const d = compareImages(desktop, page);
    t.note(`mean difference ${d.mean.toFixed(2)} per channel (bound ${MAX_MEAN_DIFFERENCE}), ` +
           `${(100 * d.farFraction).toFixed(2)} % of pixels far apart (bound ${100 * MAX_FAR_OFF_PIXELS} %)`);
    assert.ok(d.mean <= MAX_MEAN_DIFFERENCE, 'the two targets differ too much on average');
    assert.ok(d.farFraction <= MAX_FAR_OFF_PIXELS, 'too many pixels differ a lot between the targets');
  });
}

// ---- Runner ---------------------------------------------------------------------------------------

runSuite({
  suite: 'image',
  script: 'image_test',
  options: [...desktopOptions(), folderWith('dist', ['index.html', 'skyscape.js', 'skyscape.wasm'])],
  defaultOut: path.join(REPO_ROOT, 'build', 'image-e2e'),
  logPrefix: 'log',
  async setup(options, env) {
    await desktopHooks.setup(options, env);
    await startPageRig(options.dist, {}, env);
  },
  extend: (t, env) => ({
    ...desktopHooks.extend(t, env),
    url: env.isolated.url,
    /* A fresh page (openPage in page.mjs), closed when the test ends. */
    open: (options) => openPage(t, env.browser, options),
  }),
  interrupt: (env) => {
    desktopHooks.interrupt(env);
    env.browser?.close().catch(() => {});
  },
  async teardown(env) {
    await closePageRig(env);
    await desktopHooks.teardown(env);
  },
});
