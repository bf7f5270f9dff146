// Skyscape page shell: checks the browser, downloads skyscape.wasm with a progress bar, hands it
// to the Emscripten glue (skyscape.js) through the global Module object, and shows what the
// C++ side reports (first frame, warnings, fatal errors).
//
// Contract with the C++ build:
//   Module.skyscapeFirstFrame()   called once the first frame is drawn: hide the loading screen
//   Module.skyscapeWarn(text)     show a dismissable warning banner (e.g. a bad URL parameter)
//   Module.skyscapeFatal(text)    show the error overlay (e.g. a shader that failed to compile)
//   _skyscape_stats_json()        exported; returns a pointer to a UTF-8 JSON string
// URL parameters become program arguments: ?seed=42&demo -> ['--seed', '42', '--demo'].
'use strict';

(() => {
  const WASM_URL = 'skyscape.wasm';
  const GLUE_URL = 'skyscape.js';
  const TRY_CURRENT_BROWSER = 'try a current Chrome, Firefox, Edge or Safari';

  const byId = (id) => document.getElementById(id);
  const ui = {
    canvas: byId('canvas'),
    loading: byId('loading'),
    status: byId('loading-status'),
    progress: byId('loading-progress'),
    warning: byId('warning'),
    warningList: byId('warning-list'),
    warningDismiss: byId('warning-dismiss'),
    error: byId('error'),
    errorTitle: byId('error-title'),
    errorMessage: byId('error-message'),
    errorHint: byId('error-hint'),
  };

  // The page's state, also on <body data-state> for styling and tests:
  // loading -> running (first frame drawn), or error (overlay shown; it stays).
  let state = 'loading';
  // What the loader is doing, so a failure can say which step failed.
  let phase = 'checking';

  function setState(next) {
    state = next;
    document.body.dataset.state = next;
  }

  // ---- What the user sees ----------------------------------------------------------------

  /* fraction in [0, 1], or null for an indeterminate bar */
  function showProgress(text, fraction) {
    ui.status.textContent = text;
    if (fraction === null) {
      ui.progress.removeAttribute('value');
    } else {
      ui.progress.max = 1;
      ui.progress.value = fraction;
    }
  }

  function showWarning(text) {
    const item = document.createElement('li');
    item.textContent = text;
    ui.warningList.append(item);
    ui.warning.hidden = false;
    console.warn(`Skyscape: ${text}`);
  }

  ui.warningDismiss.addEventListener('click', () => {
    ui.warning.hidden = true;
    ui.warningList.replaceChildren();
  });

  // The first failure is the one worth reading; later ones are usually its consequences
  // (e.g. abort() after skyscapeFatal), so they only go to the console.
  function showFatal(title, message, hint) {
    if (state === 'error') {
      console.warn(`Skyscape (after the first error): ${title}: ${message}`);
      return;
    }
    setState('error');
    ui.errorTitle.textContent = title;
    ui.errorMessage.textContent = message || '';
    ui.errorHint.textContent = hint || 'Reload the page to try again.';
    ui.loading.hidden = true;
    ui.error.hidden = false;
    console.error(`Skyscape: ${title}${message ? `: ${message}` : ''}`);
  }

  function describe(reason) {
    if (reason && typeof reason === 'object' && 'message' in reason) {
      return `${reason.name || 'Error'}: ${reason.message}`;
    }
    return String(reason);
  }

  // Emscripten ends main() by throwing 'unwind' or an ExitStatus; neither is an error.
  function isNormalExit(reason) {
    return reason === 'unwind' || (reason && reason.name === 'ExitStatus' && reason.status === 0);
  }

  function showCrash(reason) {
    const wasmRejected = phase === 'compiling' &&
      (reason instanceof WebAssembly.CompileError || reason instanceof WebAssembly.LinkError);
    if (!wasmRejected) {
      showFatal('Skyscape stopped', describe(reason),
        'Reload the page to try again. If it happens again, the browser console has details.');
      return;
    }
    const blockedByPolicy = /disallowed|Content Security Policy|unsafe-eval/i.test(reason.message);
    showFatal(`Could not compile ${WASM_URL}`, describe(reason), blockedByPolicy
      ? `This browser does not allow WebAssembly under the page's security policy ('wasm-unsafe-eval'): ${TRY_CURRENT_BROWSER}.`
      : `The file may be damaged, or from a different build than ${GLUE_URL}: rebuild, or reload bypassing the cache.`);
  }

  // ---- Checks before anything is downloaded ----------------------------------------------

  function missingFeature() {
    if (typeof WebAssembly !== 'object') {
      return {
        title: 'This browser has no WebAssembly',
        hint: `Skyscape is compiled to WebAssembly. Enable it if a setting or extension turned it off, or ${TRY_CURRENT_BROWSER}.`,
      };
    }
    let gl = null;
    try {
      gl = document.createElement('canvas').getContext('webgl2');
    } catch (e) {
      gl = null;
    }
    if (!gl) {
      return {
        title: 'This browser has no WebGL2',
        hint: `Skyscape draws with WebGL2: enable hardware (graphics) acceleration in the browser settings, update the graphics driver, or ${TRY_CURRENT_BROWSER}.`,
      };
    }
    return null;
  }

  // ---- Loading ---------------------------------------------------------------------------

  class LoadError extends Error {
    constructor(title, message, hint) {
      super(message);
      this.title = title;
      this.hint = hint;
    }
  }

  function size(bytes) {
    return bytes < 1e6 ? `${Math.round(bytes / 1e3)} kB` : `${(bytes / 1e6).toFixed(1)} MB`;
  }

  /* Streams url into one Uint8Array, reporting progress as bytes received / Content-Length. */
  async function download(url) {
    const name = url.split('/').pop();
    const title = `Could not download ${name}`;
    const hint = location.protocol === 'file:'
      ? 'The page was opened as a file; serve it over HTTP instead, e.g. with: node web/serve.mjs'
      : 'Check the network connection and reload the page.';

    showProgress(`Downloading ${name}…`, 0);
    let response;
    try {
      response = await fetch(url);
    } catch (e) {
      throw new LoadError(title, `The request failed (${describe(e)}).`, hint);
    }
    if (!response.ok) {
      const status = `${response.status} ${response.statusText}`.trim();
      throw new LoadError(title, `The server answered ${status}.`,
        'Check that the page is served from the folder the build wrote, next to skyscape.js.');
    }

    // With Content-Encoding, Content-Length counts compressed bytes, not the bytes we read.
    const encoded = (response.headers.get('Content-Encoding') || 'identity') !== 'identity';
    const total = encoded ? 0 : Number(response.headers.get('Content-Length')) || 0;
    if (!response.body) {
      return new Uint8Array(await response.arrayBuffer());
    }

    const chunks = [];
    let received = 0;
    try {
      const reader = response.body.getReader();
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        chunks.push(value);
        received += value.length;
        if (total > 0) {
          showProgress(`Downloading ${name}: ${size(received)} of ${size(total)}`,
            Math.min(received / total, 1));
        } else {
          showProgress(`Downloading ${name}: ${size(received)}`, null);
        }
      }
    } catch (e) {
      throw new LoadError(title, `The download broke off after ${size(received)} (${describe(e)}).`, hint);
    }

    const bytes = new Uint8Array(received);
    let offset = 0;
    for (const chunk of chunks) {
      bytes.set(chunk, offset);
      offset += chunk.length;
    }
    return bytes;
  }

  /* ?seed=42&demo -> ['--seed', '42', '--demo'] */
  function argumentsFromQuery(query) {
    const args = [];
    for (const [key, value] of new URLSearchParams(query)) {
      args.push(`--${key}`);
      if (value !== '') args.push(value);
    }
    return args;
  }

  function loadGlue() {
    const script = document.createElement('script');
    script.src = GLUE_URL;
    script.onerror = () => showFatal(`Could not load ${GLUE_URL}`, '',
      'Check that the page is served from the folder the build wrote, next to skyscape.wasm.');
    document.body.append(script);
  }

  // ---- The Module object the Emscripten glue reads ---------------------------------------

  const Module = {
    canvas: ui.canvas,
    arguments: argumentsFromQuery(location.search),
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onAbort: (what) => showCrash(what),
    onRuntimeInitialized: () => {
      phase = 'starting';
      showProgress('Starting…', 1);
    },

    skyscapeFirstFrame: () => {
      if (state !== 'loading') return;
      phase = 'running';
      ui.loading.hidden = true;
      setState('running');
    },
    skyscapeWarn: (text) => showWarning(String(text)),
    skyscapeFatal: (text) => showFatal('Skyscape stopped', String(text),
      'Reload the page to try again. If it happens again, the browser console has details.'),

    // Frame statistics from the C++ side, for tests and curious users.
    skyscapeStats: () => {
      // A closure-compiled glue has no global UTF8ToString; it is on Module when exported.
      const toString = typeof UTF8ToString === 'function' ? UTF8ToString : Module.UTF8ToString;
      return JSON.parse(toString(Module._skyscape_stats_json()));
    },
  };
  window.Module = Module;

  window.addEventListener('error', (event) => {
    const reason = event.error !== undefined && event.error !== null ? event.error : event.message;
    if (!isNormalExit(reason)) showCrash(reason);
  });
  window.addEventListener('unhandledrejection', (event) => {
    if (!isNormalExit(event.reason)) showCrash(event.reason);
  });

  // Nothing restores a lost context (that would need preventDefault() and a rebuild of every GL
  // object), so say what happened instead of leaving a frozen picture.
  ui.canvas.addEventListener('webglcontextlost', () => {
    showFatal('The graphics context was lost',
      'The browser took WebGL away from this page (a GPU reset, a driver update, or too many tabs using WebGL).',
      'Reload the page to continue flying.');
  });

  // Arrow and page keys would scroll the page (or a page embedding this one) instead of flying.
  // Space scrolls on keypress, so it is stopped there: preventing its keydown would suppress
  // the keypress event that Emscripten's GLFW turns into character input.
  const SCROLL_KEYS = new Set(['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight',
    'PageUp', 'PageDown', 'Home', 'End']);
  const isFormControl = (target) => target instanceof Element &&
    (target.closest('button, input, select, textarea, [contenteditable]') !== null);
  window.addEventListener('keydown', (event) => {
    if (SCROLL_KEYS.has(event.key) && !isFormControl(event.target)) event.preventDefault();
  });
  window.addEventListener('keypress', (event) => {
    if (event.key === ' ' && !isFormControl(event.target)) event.preventDefault();
  });

  // ---- Start -----------------------------------------------------------------------------

  async function start() {
    const missing = missingFeature();
    if (missing) {
      showFatal(missing.title, '', missing.hint);
      return;
    }
    phase = 'downloading';
    try {
      Module.wasmBinary = await download(WASM_URL);
    } catch (e) {
      if (e instanceof LoadError) showFatal(e.title, e.message, e.hint);
      else showFatal(`Could not download ${WASM_URL}`, describe(e), 'Reload the page to try again.');
      return;
    }
    phase = 'compiling';
    showProgress(`Compiling ${WASM_URL}…`, null);
    loadGlue();
  }

  start();
})();
