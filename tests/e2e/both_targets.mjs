// The suites that run both targets (image, replay): the desktop binary on a private Xvfb
// (desktop.mjs: t.run) and the page in headless Chromium (browser.mjs: t.url, t.open), both set
// up once for the suite and torn down, or interrupted, together.
import { closePageRig, startPageRig } from './browser.mjs';
import { desktopHooks, desktopOptions } from './desktop.mjs';
import { openPage } from './page.mjs';
import { folderWith, runSuite } from './runner.mjs';

/* runSuite (runner.mjs) with --binary and --dist; `suite`, `script`, `defaultOut` as runSuite's. */
export function runBothTargetsSuite({ suite, script, defaultOut }) {
  return runSuite({
    suite,
    script,
    options: [...desktopOptions(), folderWith('dist', ['index.html', 'skyscape.js', 'skyscape.wasm'])],
    defaultOut,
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
}
