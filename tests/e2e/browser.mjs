// Headless Chromium for the end-to-end tests: the machine's own browser (CHROMIUM=... to use
// another), WebGL2 in software through SwiftShader, so no GPU is needed. Nothing is downloaded.
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';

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
    handleSIGINT: false, handleSIGTERM: false });
}
