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
import { runBothTargetsSuite } from './both_targets.mjs';
import { runUntilLoaded } from './desktop.mjs';
import { colourDistance, decodePng, luminance, meanColour, show } from './image.mjs';
import { assertNoErrors, waitForTerrain } from './page.mjs';
import { REPO_ROOT, test } from './runner.mjs';

const WIDTH = 640, HEIGHT = 360;
// The scenes are the classic world's (its lake, its snow above 50 m), which stays as it was.
// The classic flight model starts with the nose level (aero's trim raises it by a few degrees):
// the rows judged below are where the horizon of a level camera lies.
// Shadows are pinned to one quality, the same on both targets (auto would pick low in the page).
// So are the trees: none but in the forest's scenes.
const COMMON = { terrain: 'classic', flight: 'classic', hud: 'off', msaa: 'off', paused: 'on', view: 1536, shadows: 'high',
  trees: 'off' };
// The two targets run different GL stacks (llvmpipe vs SwiftShader through ANGLE): the same
// scene, camera and colours, but not the same rasteriser. Mean absolute difference per channel
// (0-255) must stay under this, and few pixels may differ a lot.
const MAX_MEAN_DIFFERENCE = 10;
const MAX_FAR_OFF_PIXELS = 0.05;  // fraction of pixels differing by more than 96 (sum of channels)

const RANGE = { terrain: 'continents', seed: 1, pos: '-60000,2200,-16000', heading: 287, time: 17.4, view: 30000 };
const FOREST = { terrain: 'continents', erosion: 'on', seed: 1, pos: '-7300,222,2100', heading: 20, time: 15, view: 4096 };
const RUNWAY_NIGHT = { terrain: 'continents', erosion: 'on', seed: 1, pos: '-2669,900,-6471', heading: 90, time: 22, moon: 7.4,
  view: 12000, shadows: 'off' };
const SCENES = [
  // Over the coast east of the origin: a lake ahead, snow on the peaks behind it, afternoon sun.
  { name: 'overview', flags: { seed: 1, pos: '0,150,0', heading: 0, time: 15.5 }, check: checkOverview },
  // A diagonal heading: the sky is looked up between two cube faces (once broken in SwiftShader).
  { name: 'diagonal', flags: { seed: 1, pos: '-200,140,60', heading: 45, time: 15.5 }, check: checkDiagonal },
  // Low over water looking west into a low sun: the sun's glint on the water.
  { name: 'glint', flags: { seed: 1, pos: '1400,25,0', heading: 180, time: 17 }, check: checkGlint },
  // --air scattering (the default) at a 50 km view: the far edge of the world melts into the
  // sky, at noon looking east and at sunset looking west into the sun.
  { name: 'air-noon', flags: { seed: 1, pos: '0,2000,0', heading: 0, time: 12, view: 50000 }, check: checkAirNoon },
  { name: 'air-sunset', flags: { seed: 1, pos: '0,2000,0', heading: 180, time: 17.7, view: 50000 }, check: checkAirSunset },
  // The sun low in the west-south-west behind the range 60 km west of the origin (continents):
  // the range's shadow falls across the valley to the right of its peak. The same view with
  // shadows off is the reference (checkShadows).
  { name: 'shadows', flags: { ...RANGE, shadows: 'high' }, check: checkSkyAndGround },
  { name: 'shadows-off', flags: { ...RANGE, shadows: 'off' }, check: checkSkyAndGround },
  // 20 m over the densest forest of the default world, among its trees, in the afternoon: the trees
  // stand against the sky. The same view with trees off is the reference (checkForest).
  { name: 'forest', flags: { ...FOREST, trees: 'high' }, check: checkSkyAndGround },
  { name: 'forest-off', flags: { ...FOREST, trees: 'off' }, check: checkSkyAndGround },
  // The night (core/sky/night.h), looking west from over the hills: at 19:00 the dusk's glow
  // where the sun went down; at midnight under a half moon (low in the west-south-west), the
  // moon's disc, the stars and the moonlit land.
  { name: 'dusk', flags: { seed: 1, pos: '0,150,0', heading: 180, time: 19, moon: 10 }, check: checkDusk },
  { name: 'night', flags: { seed: 1, pos: '0,150,0', heading: 200, time: 0, moon: 7.4 }, check: checkNight },
  // The airfield nearest the origin (Lindunis, docs/airfields.md) from 10 km north at 900 m, at
  // 22:00 under a half moon, off to the right of the plane: its runway's lights, and the same
  // view with --airfields off as the reference (checkRunwayLights).
  { name: 'runway-night', flags: RUNWAY_NIGHT, check: (image, t) => checkRunwayLights(image, null, t) },
  { name: 'runway-night-off', flags: { ...RUNWAY_NIGHT, airfields: 'off' }, check: checkNoRunwayLights },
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
  // The glint: bright pixels on the water below the horizon, around the sun's bearing, in the
  // colour of the sun at 17:00, which the air (--air scattering) makes warm: no bluer than red.
  const glint = countPixels(image, region(0.2, 0.5, 0.8, 0.8), (p) => luminance(p) > 170 && p.r >= p.b);
  t.note(`${glint} glint pixels below the horizon`);
  assert.ok(glint >= 20, `no sun glint on the water (${glint} bright pixels below the horizon)`);
}

// The far edge (--air scattering): the camera is level (paused at the start), so the horizon
// is the middle row, and at 360 rows (60 degrees) level ground d metres away and h below the eye
// lies 311.8 h / d rows below it. From 2000 m the end of a 50 km view (the terrain blends into
// the sky behind it from 0.5 to 0.92 of it: core/terrain/view_range.h), 42 to 52 km away, is
// rows +12..+15; ground 8 to 13 km away rows +48..+77. Strip by strip (16 of them), the sky just
// above the horizon (rows -6..-2) and the terrain at the far edge must be the same colour within
// AIR_EDGE_BOUND (the sum of the three channels' differences, 0..765), and from above the horizon
// to past the far edge (rows -12..+18) no row may step from the next by more than AIR_STEP_BOUND
// (row means): no fog edge, no seam. Measured here: edge 10 to 17, steps 5 (noon) and 19 (sunset,
// the haze's gradient over the blend); with the blend left out of shaders/lit_surface.glsl the
// sunset's edge differs from the sky by about 90 and steps by about 40 at the world's end.
const AIR_EDGE_BOUND = 24;
const AIR_STEP_BOUND = 30;

function rowsMean(image, y0, y1, x0 = 0, x1 = image.width) {
  const sum = { r: 0, g: 0, b: 0 };
  for (let y = y0; y <= y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const p = pixel(image, x, y);
      sum.r += p.r;
      sum.g += p.g;
      sum.b += p.b;
    }
  }
  const n = (y1 - y0 + 1) * (x1 - x0);
  return { r: Math.round(sum.r / n), g: Math.round(sum.g / n), b: Math.round(sum.b / n) };
}

function checkAirEdge(image, t) {
  const mid = image.height / 2;
  let total = 0, worst = 0;
  const strips = 16;  // columns in strips of 40 px, each compared on its own
  for (let i = 0; i < strips; ++i) {
    const x0 = Math.floor(i * image.width / strips), x1 = Math.floor((i + 1) * image.width / strips);
    const d = colourDistance(rowsMean(image, mid - 6, mid - 2, x0, x1), rowsMean(image, mid + 12, mid + 15, x0, x1));
    total += d;
    worst = Math.max(worst, d);
  }
  const sky = rowsMean(image, mid - 6, mid - 2), edge = rowsMean(image, mid + 12, mid + 15);
  let step = 0;
  for (let y = mid - 12; y < mid + 18; ++y) {
    step = Math.max(step, colourDistance(rowsMean(image, y, y), rowsMean(image, y + 1, y + 1)));
  }
  t.note(`sky above the horizon ${show(sky)}, far edge ${show(edge)}: per strip ${(total / strips).toFixed(1)} on average, ` +
         `${worst} at most (bound ${AIR_EDGE_BOUND}); largest step between rows around the horizon ${step} (bound ${AIR_STEP_BOUND})`);
  assert.ok(worst <= AIR_EDGE_BOUND, `the far edge of the terrain differs from the sky above it by ${worst}: a fog edge`);
  assert.ok(step <= AIR_STEP_BOUND, `a step of ${step} between rows at the horizon: a visible edge`);
  return { sky, edge, mid };
}

function checkAirNoon(image, t) {
  const sky = meanColour(image, region(0.0, 0.0, 1.0, 0.08));
  const { edge, mid } = checkAirEdge(image, t);
  t.note(`sky overhead ${show(sky)}`);
  assert.ok(sky.b > sky.r + 60 && sky.b > 150, `the noon sky overhead is not blue: ${show(sky)}`);
  assert.ok(edge.b > edge.r, `the horizon at noon is not pale blue: ${show(edge)}`);
  // The aerial perspective: ground 8 to 13 km away is nearer the horizon's colour than the ground
  // 3.5 to 4 km away (the bottom rows, either side of the aircraft).
  const bottom = Math.floor(image.height * 0.9), third = Math.floor(image.width / 3);
  const far = rowsMean(image, mid + 48, mid + 77);
  const left = rowsMean(image, bottom, image.height - 1, 0, third), right = rowsMean(image, bottom, image.height - 1, 2 * third, image.width);
  const near = { r: (left.r + right.r) / 2, g: (left.g + right.g) / 2, b: (left.b + right.b) / 2 };
  t.note(`ground 8-13 km away ${show(far)}, near ground ${show(near)}`);
  assert.ok(colourDistance(far, edge) < colourDistance(near, edge), 'the far ground is not nearer the horizon colour');
}

function checkAirSunset(image, t) {
  const { edge } = checkAirEdge(image, t);
  // Looking into the setting sun: a warm, bright horizon, a darker and bluer sky above.
  const high = meanColour(image, region(0.0, 0.0, 1.0, 0.08));
  t.note(`sky overhead ${show(high)}`);
  assert.ok(edge.r > edge.b + 40, `the horizon below the setting sun is not red-orange: ${show(edge)}`);
  assert.ok(high.b > high.r && luminance(high) < luminance(edge), `the sky overhead is not a darker blue: ${show(high)}`);
}

// The night's pictures. Measured here, the same on both targets: at 19:00 the sky over the
// horizon rgb(46, 28, 29) under an overhead rgb(8, 8, 17), the land 81 (luminance); at midnight
// the land 18.7 (it was 6 before the moon and the eye's adaptation), 28 stars, the moon's disc
// 15 pixels.
const NIGHT_SKY = region(0.0, 0.0, 1.0, 0.45);
const BELOW_PAGE_BUTTONS = region(0.0, 0.15, 1.0, 0.45);  // the page's buttons are white, top right

/* Stars: pixels of the sky brighter than the pixels around them, not the moon. */
function countStars(image) {
  let stars = 0;
  for (let y = 1; y < Math.floor(image.height * NIGHT_SKY.y1); ++y) {
    for (let x = 2; x < image.width - 1; ++x) {
      const l = luminance(pixel(image, x, y));
      if (l <= 35 || l >= 170) continue;
      const around = Math.max(luminance(pixel(image, x - 1, y)), luminance(pixel(image, x + 1, y)),
        luminance(pixel(image, x, y - 1)), luminance(pixel(image, x, y + 1)));
      stars += l >= around && l > luminance(pixel(image, x - 2, y)) + 12;
    }
  }
  return stars;
}

function checkDusk(image, t) {
  const mid = image.height / 2;
  const glow = rowsMean(image, mid - 30, mid - 6), overhead = meanColour(image, region(0.0, 0.0, 1.0, 0.08));
  const land = luminance(meanColour(image, region(0.0, 0.75, 1.0, 1.0)));
  t.note(`sky over the western horizon ${show(glow)}, overhead ${show(overhead)}, land ${land.toFixed(1)}, ` +
         `${countStars(image)} stars`);
  assert.ok(glow.r > glow.b + 15 && luminance(glow) > luminance(overhead) + 8,
    `no dusk glow over the horizon where the sun set: ${show(glow)} under ${show(overhead)}`);
  assert.ok(luminance(overhead) > 3 && luminance(overhead) < 50, `the dusk's sky overhead is not dark: ${show(overhead)}`);
  assert.ok(land > 12, `the land at dusk is black (${land.toFixed(1)})`);
}

function checkNight(image, t) {
  const sky = meanColour(image, region(0.0, 0.0, 1.0, 0.08));
  const land = luminance(meanColour(image, region(0.0, 0.6, 1.0, 1.0)));
  const moon = countPixels(image, BELOW_PAGE_BUTTONS, (p) => luminance(p) >= 170), stars = countStars(image);
  t.note(`night sky ${show(sky)}, land ${land.toFixed(1)}, the moon ${moon} pixels, ${stars} stars`);
  assert.ok(sky.b > sky.r && luminance(sky) > 3 && luminance(sky) < 40, `the night sky is not a dark blue: ${show(sky)}`);
  assert.ok(land > 12, `the moonlit land is too dark to read (${land.toFixed(1)}; 6 without the moon)`);
  assert.ok(moon >= 6 && moon < 200, `no moon's disc in the sky (${moon} bright pixels)`);
  assert.ok(stars >= 10, `too few stars (${stars})`);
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

const rendered = new Map();  // 'scene target' -> picture, for tests that compare scenes
for (const scene of SCENES) {
  let desktop = null, page = null;
  test(`${scene.name}: desktop`, async (t) => {
    desktop = await renderDesktop(t, scene);
    rendered.set(`${scene.name} desktop`, desktop);
    scene.check(desktop, t);
  });
  test(`${scene.name}: page`, async (t) => {
    page = await renderPage(t, scene);
    rendered.set(`${scene.name} page`, page);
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

// The range's shadow, on each target: against the same view with shadows off, the valley right
// of the peak is darker, the sunlit slopes and the sky are as they were (no acne: a surface that
// shades itself darkens where it is lit), and nothing is brighter. Measured here (desktop): the
// valley 69.0 -> 62.4 (x0.90) on both targets, the slopes and the sky unchanged, 1.3 % of the
// picture darker by over 15 %, none brighter.
const SHADOWED_VALLEY = region(0.69, 0.61, 0.88, 0.72);  // the wedge right of the peak
const SUNLIT_SLOPES = region(0.0, 0.75, 0.3, 1.0);       // the near slopes facing the sun, bottom left
const SKY = region(0.0, 0.0, 1.0, 0.45);

function checkShadows(on, off, t) {
  const lum = (image, r) => luminance(meanColour(image, r));
  const valley = [lum(off, SHADOWED_VALLEY), lum(on, SHADOWED_VALLEY)];
  const slope = [lum(off, SUNLIT_SLOPES), lum(on, SUNLIT_SLOPES)];
  const sky = [lum(off, SKY), lum(on, SKY)];
  let darker = 0, brighter = 0;
  for (let y = 0; y < on.height; ++y) {
    for (let x = 0; x < on.width; ++x) {
      const a = luminance(pixel(off, x, y)), b = luminance(pixel(on, x, y));
      darker += b < 0.85 * a;
      brighter += b > 1.02 * a + 1;
    }
  }
  const n = on.width * on.height;
  t.note(`valley ${valley[0].toFixed(1)} -> ${valley[1].toFixed(1)}, sunlit slopes ${slope[0].toFixed(1)} -> ` +
         `${slope[1].toFixed(1)}, sky ${sky[0].toFixed(1)} -> ${sky[1].toFixed(1)}; ${(100 * darker / n).toFixed(2)} % ` +
         `of pixels darker by over 15 %, ${(100 * brighter / n).toFixed(3)} % brighter`);
  assert.ok(valley[1] < 0.94 * valley[0], 'the valley in the range\'s shadow is not darker with shadows on');
  assert.ok(Math.abs(slope[1] - slope[0]) < 0.02 * slope[0], 'the sunlit slopes changed with shadows on: acne');
  assert.ok(Math.abs(sky[1] - sky[0]) < 0.5, 'the sky changed with shadows on');
  assert.ok(darker > 0.005 * n, 'almost nothing is in shadow');
  assert.ok(brighter < 0.001 * n, 'shadows made pixels brighter');
}

for (const target of ['desktop', 'page']) {
  test(`shadows: the range's shadow (${target})`, (t) => {
    const on = rendered.get(`shadows ${target}`), off = rendered.get(`shadows-off ${target}`);
    assert.ok(on && off, 'a picture was not rendered');
    checkShadows(on, off, t);
  });
}

// The forest's trees against the sky, on each target: each column's skyline (the first row from a
// quarter of the way down that is not sky) is, with trees, jagged (its rise over 8 columns) and
// above the flat horizon of the same view without them; and what is below is green. Measured
// here, the same on both targets: roughness 2.26 px with trees, 0.61 without; 25 % of the columns
// above the horizon (row 169), the nearest tree's top 71 rows above it.
const isSky = (p) => p.b > p.g + 8 && luminance(p) > 90;

function skyline(image) {
  const rows = [];
  for (let x = 0; x < image.width; ++x) {
    let y = Math.floor(image.height * 0.25);
    while (y < image.height - 1 && isSky(pixel(image, x, y))) ++y;
    rows.push(y);
  }
  return rows;
}

function checkForest(on, off, t) {
  const a = skyline(on), b = skyline(off);
  const roughness = (rows) => rows.slice(8).reduce((sum, y, i) => sum + Math.abs(y - rows[i]), 0) / (rows.length - 8);
  const horizon = [...b].sort((p, q) => p - q)[b.length >> 1];
  const above = a.filter((y) => y < horizon - 4).length / a.length;
  const highest = Math.min(...a);
  const canopy = meanColour(on, region(0.0, 0.7, 1.0, 1.0));
  t.note(`skyline roughness ${roughness(a).toFixed(2)} px with trees, ${roughness(b).toFixed(2)} without; horizon at row ` +
         `${horizon} without, ${(100 * above).toFixed(0)} % of columns above it with trees (the highest at row ${highest}); ` +
         `below: ${show(canopy)}`);
  assert.ok(roughness(a) > 2.5 * roughness(b) + 0.3, 'the skyline with trees is not jagged');
  assert.ok(above > 0.1 && highest < horizon - 30, 'the trees do not stand above the horizon');
  assert.ok(canopy.g > canopy.r && canopy.g > canopy.b, `the forest is not green: ${show(canopy)}`);
}

for (const target of ['desktop', 'page']) {
  test(`forest: trees against the sky (${target})`, (t) => {
    const on = rendered.get(`forest ${target}`), off = rendered.get(`forest-off ${target}`);
    assert.ok(on && off, 'a picture was not rendered');
    checkForest(on, off, t);
  });
}

// The runway's lights from 10 km: 2.5 km west of the line of flight, 14 degrees right of the nose
// and 4 degrees under the horizon, where the same view with --airfields off has nothing bright.
const RUNWAY_AHEAD = region(0.55, 0.5, 0.85, 0.7);
const bright = (p) => luminance(p) > 120;

function checkNoRunwayLights(image, t) {
  const lit = countPixels(image, RUNWAY_AHEAD, bright);
  t.note(`${lit} bright pixels where the runway would be`);
  assert.equal(lit, 0, 'something bright where there is no airfield');
}

function checkRunwayLights(on, off, t) {
  const lit = countPixels(on, RUNWAY_AHEAD, bright);
  let brighter = 0;
  if (off) {
    for (let y = 0; y < on.height; ++y) {
      for (let x = 0; x < on.width; ++x) brighter += luminance(pixel(on, x, y)) > luminance(pixel(off, x, y)) + 80;
    }
  }
  t.note(`${lit} bright pixels where the runway is` + (off ? `, ${brighter} pixels lit against --airfields off` : ''));
  assert.ok(lit >= 6, `the runway's lights do not show from 10 km (${lit} bright pixels)`);
  if (off) assert.ok(brighter >= 6 && brighter < 400, `${brighter} pixels differ from the view without airfields`);
}

for (const target of ['desktop', 'page']) {
  test(`runway-night: its lights against no airfield (${target})`, (t) => {
    const on = rendered.get(`runway-night ${target}`), off = rendered.get(`runway-night-off ${target}`);
    assert.ok(on && off, 'a picture was not rendered');
    checkRunwayLights(on, off, t);
  });
}

// ---- Runner ---------------------------------------------------------------------------------------

runBothTargetsSuite({ suite: 'image', script: 'image_test', defaultOut: path.join(REPO_ROOT, 'build', 'image-e2e') });
