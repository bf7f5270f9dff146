// Screenshot pixels for the end-to-end tests (page and desktop): a small PNG decoder (no
// packages; 8-bit colour, and the heightmap export's 16-bit grey) and colour helpers.
import assert from 'node:assert/strict';
import zlib from 'node:zlib';

const PNG_SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

/* A PNG's header fields and its image data inflated (the IDAT chunks' zlib stream, filters still on). */
function readPng(buffer, what) {
  assert.ok(buffer.subarray(0, 8).equals(PNG_SIGNATURE), `${what} is not a PNG`);
  let offset = 8;
  let header = null;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString('latin1', offset + 4, offset + 8);
    const data = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      const [bitDepth, colourType, , , interlace] = data.subarray(8, 13);
      header = { width: data.readUInt32BE(0), height: data.readUInt32BE(4), bitDepth, colourType, interlace };
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    offset += 12 + length;
  }
  assert.ok(header, `${what} has no IHDR chunk`);
  return { ...header, raw: zlib.inflateSync(Buffer.concat(idat)) };
}

/* The rows of inflated PNG data with each row's filter undone: height x stride bytes. */
function unfilter(raw, height, stride, bytesPerPixel) {
  assert.equal(raw.length, height * (stride + 1), 'the image data is not one filter byte and a row per row');
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    assert.ok(filter <= 4, `row ${y} has filter type ${filter}`);
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = pixels.subarray(y * stride, (y + 1) * stride);
    const above = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let i = 0; i < stride; ++i) {
      const a = i >= bytesPerPixel ? out[i - bytesPerPixel] : 0;
      const b = above[i];
      const c = i >= bytesPerPixel ? above[i - bytesPerPixel] : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[i] = (line[i] + predictor) & 0xff;
    }
  }
  return pixels;
}

/* Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Chromium's screenshots are). */
export function decodePng(buffer) {
  const { width, height, bitDepth, colourType, interlace, raw } = readPng(buffer, 'screenshot');
  assert.ok(bitDepth === 8 && (colourType === 2 || colourType === 6) && interlace === 0,
    `unsupported PNG (bit depth ${bitDepth}, colour type ${colourType}, interlace ${interlace})`);
  const channels = colourType === 6 ? 4 : 3;
  return { width, height, channels, pixels: unfilter(raw, height, width * channels, channels) };
}

/* Decodes a 16-bit greyscale, non-interlaced PNG (the heightmap export): samples row by row, top first. */
export function decodeGreyPng16(buffer) {
  const { width, height, bitDepth, colourType, interlace, raw } = readPng(buffer, 'heightmap');
  assert.ok(bitDepth === 16 && colourType === 0 && interlace === 0,
    `not a 16-bit greyscale PNG (bit depth ${bitDepth}, colour type ${colourType}, interlace ${interlace})`);
  const bytes = unfilter(raw, height, width * 2, 2);
  const samples = new Uint16Array(width * height);
  for (let i = 0; i < samples.length; ++i) samples[i] = bytes.readUInt16BE(2 * i);  // PNG's samples are big-endian
  return { width, height, samples };
}

/* Mean colour {r, g, b} of a rectangle given in fractions of the image size. */
export function meanColour(image, { x0, y0, x1, y1 }) {
  const left = Math.floor(x0 * image.width), right = Math.ceil(x1 * image.width);
  const top = Math.floor(y0 * image.height), bottom = Math.ceil(y1 * image.height);
  const sum = [0, 0, 0];
  for (let y = top; y < bottom; ++y) {
    for (let x = left; x < right; ++x) {
      const i = (y * image.width + x) * image.channels;
      for (let k = 0; k < 3; ++k) sum[k] += image.pixels[i + k];
    }
  }
  const n = (right - left) * (bottom - top);
  return { r: Math.round(sum[0] / n), g: Math.round(sum[1] / n), b: Math.round(sum[2] / n) };
}

export const colourDistance = (p, q) => Math.abs(p.r - q.r) + Math.abs(p.g - q.g) + Math.abs(p.b - q.b);
export const luminance = (p) => 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
export const show = (p) => `rgb(${p.r}, ${p.g}, ${p.b})`;

/*
 * The far view's hole check (the desktop's and the page's test lod-holes), for a view from high up looking at
 * the horizon: `haze` is the sky just above the skyline (rows 36..42 %), the colour a hole in
 * the terrain shows; `near` counts the pixels below the skyline (rows 60 % down, the middle
 * third left out: the aircraft) within a colour distance of 30 of it, out of `counted`. The
 * terrain a few km below the camera is not fogged, so no more than `allowed` (0.5 %: stray
 * pixels of pale water or snow) should.
 */
export function skyBelowSkyline(image) {
  const haze = meanColour(image, { x0: 0.05, y0: 0.36, x1: 0.95, y1: 0.42 });
  let near = 0, counted = 0;
  for (let y = Math.floor(image.height * 0.6); y < image.height; ++y) {
    for (let x = 0; x < image.width; ++x) {
      if (x > image.width * 0.33 && x < image.width * 0.67) continue;  // the aircraft
      const i = (y * image.width + x) * image.channels;
      const p = { r: image.pixels[i], g: image.pixels[i + 1], b: image.pixels[i + 2] };
      near += colourDistance(p, haze) < 30;
      ++counted;
    }
  }
  return { haze, near, counted, allowed: counted * 0.005 };
}

/*
 * Mean absolute difference of two images of one size per horizontal band: `bands` values (top
 * first), each the mean over the band's pixels and the R, G, B channels (0..255).
 */
export function bandDifferences(a, b, bands) {
  assert.ok(a.width === b.width && a.height === b.height, `images of ${a.width}x${a.height} and ${b.width}x${b.height}`);
  const sums = new Array(bands).fill(0), counts = new Array(bands).fill(0);
  for (let y = 0; y < a.height; ++y) {
    const band = Math.floor((y * bands) / a.height);
    let sum = 0;
    for (let x = 0; x < a.width; ++x) {
      const i = (y * a.width + x) * a.channels, j = (y * b.width + x) * b.channels;
      sum += Math.abs(a.pixels[i] - b.pixels[j]) + Math.abs(a.pixels[i + 1] - b.pixels[j + 1]) +
        Math.abs(a.pixels[i + 2] - b.pixels[j + 2]);
    }
    sums[band] += sum;
    counts[band] += 3 * a.width;
  }
  return sums.map((sum, band) => sum / counts[band]);
}
