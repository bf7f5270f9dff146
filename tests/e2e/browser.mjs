// Headless Chromium for the end-to-end tests: the machine's own browser (CHROMIUM=... to use
// another), WebGL2 in software through SwiftShader, so no GPU is needed. Nothing is downloaded.
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { scaled } from './runner.mjs';

// The first of these on PATH (CHROMIUM=... overrides).
function findChromium() {
  for (const name of ['chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable']) {
    for (const dir of (process.env.PATH || '').split(path.delimiter)) {
      const candidate = path.join(dir, name);
      if (fs.existsSync(candidate)) return candidate;
    }
  }
  return '/usr/bin/chromium';
}

export const CHROMIUM = process.env.CHROMIUM || findChromium();
export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--enable-unsafe-swiftshader', '--use-angle=swiftshader'];

export function launchChromium() {
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS,
    handleSIGINT: false, handleSIGTERM: false, timeout: scaled(180000) });
}

/*
 * Serves dist on free 127.0.0.1 ports, cross-origin isolated (COOP/COEP) at rig.isolated.url
 * and, with plain, also without those headers at rig.plain.url, and launches Chromium
 * (rig.browser). Fills `rig` as it goes, so that closePageRig(rig) also ends a partial start.
 */
export async function startPageRig(dist, { plain = false } = {}, rig = {}) {
  const { startServer } = await import('../../web/serve.mjs');
  rig.isolated = await startServer({ dir: dist, port: 0, isolation: true });
  if (plain) rig.plain = await startServer({ dir: dist, port: 0, isolation: false });
  rig.browser = await launchChromium();
  return rig;
}

export async function closePageRig(rig) {
  await rig.browser?.close().catch(() => {});
  await rig.isolated?.close();
  await rig.plain?.close();
}
