// Skyscape page shell: checks the browser, downloads skyscape.wasm with a progress bar and
// compiles it meanwhile (streaming), loads the Emscripten glue (skyscape.js) beside the download
// and hands it the compiled module (Module.instantiateWasm), shows what the C++ side
// reports (first frame, warnings, fatal errors, a lost graphics context), and adds the page's own
// controls: fullscreen, a link to the current place, and on-screen touch controls.
//
// Contract with the C++ build:
//   Module.skyscapeStartingStep(text, done)  the program's start: the step about to run, and the
//                                 share of the start done (the program runs a step a frame)
//   Module.skyscapeFirstFrame()   called once the first frame is drawn: hide the loading screen
//   Module.skyscapeShareFlight(bytes)  the HUD's Share flight: a link holding the recording
//   Module.skyscapeWarn(text)     show a dismissable warning banner (e.g. a bad URL parameter)
//   Module.skyscapeFatal(text)    show the error overlay (e.g. a shader that failed to compile)
//   _skyscape_stats_json()        exported; returns a pointer to a UTF-8 JSON string
//   _skyscape_set_touch(x, y, throttle, active)   exported; the touch controls act as a gamepad
//   _skyscape_set_keyboard(toTheApp)  exported; 0 while a text field of the page has focus
//   _skyscape_cycle_hud()         exported; the HUD button: as the H key (pilot, full, compact, hidden)
//   _skyscape_toggle_mute()       exported; the speaker button: as the M key
//   _skyscape_set_brakes(held)    exported; the touch brake button: the B key held (1) or let go (0)
// The program pauses itself while the WebGL context is lost and rebuilds its GL objects when
// the browser restores it; this page only says what is going on meanwhile.
// URL parameters become program arguments: ?seed=42&demo -> ['--seed', '42', '--demo'].
// A browser that refuses fullscreen, pointer lock or the clipboard gets a notice, not an error.
// Performance marks (for tests and benchmarks): skyscape:wasm-downloaded,
// skyscape:runtime-initialized, skyscape:first-frame.
'use strict';

(() => {
  // Two builds of the same program: with worker threads for the terrain (needs a cross-origin
  // isolated page, i.e. SharedArrayBuffer), and without (any static host).
  const THREADED = self.crossOriginIsolated === true && typeof SharedArrayBuffer === 'function';
  let WASM_URL = THREADED ? 'skyscape-mt.wasm' : 'skyscape.wasm';
  let GLUE_URL = THREADED ? 'skyscape-mt.js' : 'skyscape.js';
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
    contextLost: byId('context-lost'),
    contextLostHint: byId('context-lost-hint'),
    copyLink: byId('copy-link'),
    fullscreen: byId('fullscreen'),
    hudToggle: byId('hud-toggle'),
    sound: byId('sound'),
    share: byId('share'),
    shareUrl: byId('share-url'),
    shareLabel: byId('share-label'),
    shareClose: byId('share-close'),
    toast: byId('toast'),
    touchControls: byId('touch-controls'),
    stick: byId('stick'),
    throttle: byId('throttle'),
    brakes: byId('brakes'),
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

  // The last lines the program wrote to stderr: an assertion prints its message there, then
  // calls abort(), which reaches onAbort with no text of its own.
  const recentErrors = [];
  function rememberError(text) {
    recentErrors.push(String(text));
    if (recentErrors.length > 8) recentErrors.shift();
  }

  function showAbort(what) {
    const text = what === undefined || what === null || String(what) === '' ? '' : describe(what);
    const details = [text, ...recentErrors].filter((line) => line !== '').join('\n');
    showFatal('Skyscape stopped', details || 'The program aborted (abort() or a failed assertion).',
      'Reload the page to try again. If it happens again, the browser console has details.');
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
    // The terrain generator runs in WebAssembly SIMD (128-bit lanes; every current browser has
    // them): one build, so a browser without them is told, as for WebGL2. The probe is a module
    // of one function that uses two SIMD instructions (i8x16.splat, i8x16.popcnt).
    const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0,
      65, 0, 253, 15, 253, 98, 11]);
    if (!WebAssembly.validate(SIMD_PROBE)) {
      return {
        title: 'This browser has no WebAssembly SIMD',
        hint: `Skyscape's terrain generator uses WebAssembly SIMD (Chrome and Edge 91, Firefox 89, Safari 16.4 and later): update the browser, or ${TRY_CURRENT_BROWSER}.`,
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
    // Give the probe's context back at once: browsers keep only a few alive per page.
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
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

  /* The response to url, or a LoadError naming what failed (the request, or the server's answer). */
  async function request(url) {
    const name = url.split('/').pop();
    showProgress(`Downloading ${name}…`, 0);
    let response;
    try {
      response = await fetch(url);
    } catch (e) {
      throw new LoadError(`Could not download ${name}`, `The request failed (${describe(e)}).`, downloadHint());
    }
    if (!response.ok) {
      const status = `${response.status} ${response.statusText}`.trim();
      const error = new LoadError(`Could not download ${name}`, `The server answered ${status}.`,
        'Check that the page is served from the folder the build wrote, next to skyscape.js.');
      error.status = response.status;
      throw error;
    }
    return response;
  }

  function downloadHint() {
    return location.protocol === 'file:'
      ? 'The page was opened as a file; serve it over HTTP instead, e.g. with: node web/serve.mjs'
      : 'Check the network connection and reload the page.';
  }

  /*
   * Compiles the WebAssembly of `response` while it downloads (streaming compilation), showing
   * the bytes received against Content-Length. Resolves to the compiled module once both the
   * download and the compilation are done; a broken download is a LoadError, a file that is no
   * WebAssembly the CompileError itself.
   */
  async function downloadAndCompile(response, url) {
    const name = url.split('/').pop();
    // With Content-Encoding, Content-Length counts compressed bytes, not the bytes we read.
    const encoded = (response.headers.get('Content-Encoding') || 'identity') !== 'identity';
    const total = encoded ? 0 : Number(response.headers.get('Content-Length')) || 0;
    const brokeOff = (received, e) => new LoadError(`Could not download ${name}`,
      `The download broke off${received > 0 ? ` after ${size(received)}` : ''} (${describe(e)}).`, downloadHint());
    if (!response.body || typeof WebAssembly.compileStreaming !== 'function') {
      let bytes;
      try {
        bytes = await response.arrayBuffer();
      } catch (e) {
        throw brokeOff(0, e);
      }
      performance.mark('skyscape:wasm-downloaded');
      phase = 'compiling';
      showProgress(`Compiling ${name}…`, null);
      return WebAssembly.compile(bytes);
    }
    const [toCompiler, toCount] = response.body.tee();
    const compiled = WebAssembly.compileStreaming(new Response(toCompiler, { headers: { 'Content-Type': 'application/wasm' } }));
    compiled.catch(() => {});  // awaited below, once the download's own failure has had its say
    let received = 0;
    try {
      const reader = toCount.getReader();
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        received += value.length;
        if (total > 0) {
          showProgress(`Downloading ${name}: ${size(received)} of ${size(total)}`, Math.min(received / total, 1));
        } else {
          showProgress(`Downloading ${name}: ${size(received)}`, null);
        }
      }
    } catch (e) {
      throw brokeOff(received, e);
    }
    performance.mark('skyscape:wasm-downloaded');
    phase = 'compiling';
    showProgress(`Compiling ${name}…`, null);
    return compiled;
  }

  /* ?seed=42&demo -> ['--seed=42', '--demo']: one argument a parameter, so a nameless one
     (?=5) is reported as such, not as a stray '--' and '5' */
  function argumentsFromQuery(query) {
    const args = [];
    for (const [key, value] of new URLSearchParams(query)) {
      if (key === 'replay') continue;  // a flight's link: linkedFlight() below
      args.push(value === '' ? `--${key}` : `--${key}=${value}`);
    }
    return args;
  }

  // ---- Flights shared as links (docs/replays.md) ------------------------------------------
  // A link's fragment (#replay=..., or ?replay=...) holds a recorded flight: the recording's
  // bytes compressed (deflate) and written in base64url. The page unpacks it while the program
  // downloads and hands it to the program before its main runs (_skyscape_link_flight), which
  // then flies it as the desktop flies --replay's file.

  const LONGEST_LINK = 32 * 1024;  // characters: longer links break in mail and chat, and some browsers refuse them

  function linkedFlight() {
    const hash = new URLSearchParams(location.hash.slice(1)).get('replay');
    return hash ?? new URLSearchParams(location.search).get('replay');
  }

  async function deflated(bytes, inflate) {
    const stream = new Blob([bytes]).stream().pipeThrough(inflate ? new DecompressionStream('deflate-raw') : new CompressionStream('deflate-raw'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  function fromBase64Url(text) {
    if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('it holds characters a flight\'s link does not');
    const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
    return Uint8Array.from(binary, (c) => c.charCodeAt(0));
  }

  function toBase64Url(bytes) {
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }

  // The link's flight, unpacked (null when there is none; a warning, and null, when it is broken).
  const sharedFlight = (async () => {
    const text = linkedFlight();
    if (text === null) return null;
    try {
      if (typeof DecompressionStream !== 'function') throw new Error('this browser cannot unpack it (no DecompressionStream)');
      return await deflated(fromBase64Url(text.trim()), true);
    } catch (e) {
      showWarning(`The link's flight could not be read (${describe(e)}): the page flies as it would without it.`);
      return null;
    }
  })();

  async function shareFlight(bytes) {
    let link;
    try {
      if (typeof CompressionStream !== 'function') throw new Error('this browser cannot pack it (no CompressionStream)');
      link = `${location.href.split(/[?#]/)[0]}#replay=${toBase64Url(await deflated(bytes, false))}`;
    } catch (e) {
      showToast(`The flight could not be made a link: ${describe(e)}`);
      return;
    }
    window.skyscapeFlightLink = link;  // for tests and the curious
    if (link.length > LONGEST_LINK) {
      showToast(`This flight is too long for a link (${Math.round(link.length / 1024)} kB): Save flight keeps it as a file`);
      return;
    }
    try {
      await navigator.clipboard.writeText(link);
      ui.share.hidden = true;
      showToast(`Link to the flight copied (${(link.length / 1024).toFixed(1)} kB)`);
    } catch (e) {
      refused('clipboard', e);
      showLinkBox(link, 'Copy this link to share the flight:');
    }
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
    printErr: (text) => {
      // The threaded glue's advice, once, when the main thread waits on a worker (the air's first
      // bake, which never needs the main thread): no error of the program's, so not one an abort
      // message should quote.
      if (!String(text).startsWith('Blocking on the main thread is very dangerous')) rememberError(text);
      console.warn(text);
    },
    // While compiling, abort() carries the CompileError or LinkError, which showCrash explains;
    // afterwards it means the program stopped itself (abort(), a failed assertion).
    onAbort: (what) => (phase === 'compiling' ? showCrash(what) : showAbort(what)),
    // The glue loads beside the download and asks here for its instance: made from the module
    // compiled while downloading, once that is done (never, after a failed download).
    instantiateWasm: (imports, receiveInstance) => {
      wasmModule.then((module) => WebAssembly.instantiate(module, imports)
        .then((instance) => receiveInstance(instance, module), showCrash), () => {});  // start() tells a failed download
      return {};
    },
    // The program's main runs once the loading screen has been painted saying so (after the next
    // animation frame): its settings and the WebGL context take a while of the main thread.
    noInitialRun: true,
    onRuntimeInitialized: () => {
      phase = 'starting';
      performance.mark('skyscape:runtime-initialized');
      showProgress('Starting the program: its settings and its WebGL context…', 0);
      sharedFlight.then((flight) => {
        if (flight) {
          const ptr = Module._malloc(flight.length);  // the program keeps a copy
          Module.HEAPU8.set(flight, ptr);
          Module._skyscape_link_flight(ptr, flight.length);
          Module._free(ptr);
        }
        requestAnimationFrame(() => setTimeout(() => Module.callMain(Module.arguments)));
      });
    },
    skyscapeShareFlight: (bytes) => { shareFlight(bytes); },
    skyscapeStartingStep: (text, done) => {
      if (state === 'loading') showProgress(String(text), done);
    },

    skyscapeFirstFrame: () => {
      if (state !== 'loading') return;
      performance.mark('skyscape:first-frame');
      phase = 'running';
      ui.loading.hidden = true;
      setState('running');
      if (touchWanted) showTouchControls();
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

    // Plays an input script (the desktop's --script format: "0.0 press W", "2.0 release W",
    // "1.0 axis pitch 0.3") from now on. Returns "" or what is wrong with it (line number).
    skyscapeRunScript: (text) => {
      text = String(text);
      const size = Module.lengthBytesUTF8(text) + 1;
      const ptr = Module._malloc(size);
      try {
        Module.stringToUTF8(text, ptr, size);
        // The length goes along: a NUL inside the text is part of it, not its end.
        return Module.UTF8ToString(Module._skyscape_run_script(ptr, size - 1));
      } finally {
        Module._free(ptr);
      }
    },
  };
  window.Module = Module;

  window.addEventListener('error', (event) => {
    const reason = event.error !== undefined && event.error !== null ? event.error : event.message;
    if (!isNormalExit(reason)) showCrash(reason);
  });
  window.addEventListener('unhandledrejection', (event) => {
    if (isNormalExit(event.reason)) return;
    // A refusal whose promise nobody handled (e.g. a request the glue makes): a notice only.
    if (isRefusal(event.reason)) {
      event.preventDefault();
      refused('request', event.reason);
      return;
    }
    showCrash(event.reason);
  });

  // ---- Refused permissions -----------------------------------------------------------------
  // The browser may refuse fullscreen, pointer lock or the clipboard: no user gesture, a
  // permissions policy, a setting, a headless browser. Their promises reject ("TypeError:
  // Permissions check failed", "NotAllowedError: A user gesture is required..."). That is a
  // notice to the person, never a fatal error, so every such request is handled where it is
  // made, the glue's included (it ignores the promises it gets back).

  const REFUSAL_NOTICES = {
    fullscreen: 'The browser did not allow fullscreen here.',
    'pointer lock': 'The browser did not let the page capture the mouse; the keyboard still steers.',
    request: 'The browser refused a request of this page (fullscreen, mouse capture or the clipboard).',
  };

  /* Whether a rejection reason is the browser refusing a permission rather than a failure. */
  function isRefusal(reason) {
    if (!reason || typeof reason !== 'object') return false;
    const name = String(reason.name || '');
    if (name === 'NotAllowedError') return true;
    return ['TypeError', 'SecurityError', 'WrongDocumentError', 'InvalidStateError'].includes(name) &&
      /permission|user (gesture|activation)|not allowed|denied|full ?screen|pointer ?lock|clipboard|document (is )?not (active|focused)/i
        .test(String(reason.message || ''));
  }

  function refused(what, reason) {
    console.warn(`Skyscape: ${what} refused (${describe(reason)})`);
    if (what !== 'clipboard') showToast(REFUSAL_NOTICES[what] || REFUSAL_NOTICES.request);
  }

  /* Makes object[name]() (a request that returns a promise) turn a refusal into a notice. */
  function noticeRefusals(object, name, what) {
    const request = object[name];
    if (typeof request !== 'function') return;
    object[name] = function requestWithNotice(...args) {
      const result = request.apply(this, args);
      if (result && typeof result.then === 'function') result.then(undefined, (e) => refused(what, e));
      return result;
    };
  }

  // ---- A lost WebGL context --------------------------------------------------------------
  // The browser may take WebGL away (a GPU reset, a driver update, too many tabs using WebGL).
  // The program pauses and, once the context is back, rebuilds everything and flies on.

  const CONTEXT_HINT_AFTER_MS = 10000;
  let contextHintTimer = 0;
  ui.canvas.addEventListener('webglcontextlost', () => {
    ui.contextLost.hidden = false;
    ui.contextLostHint.hidden = true;
    clearTimeout(contextHintTimer);
    contextHintTimer = setTimeout(() => { ui.contextLostHint.hidden = false; }, CONTEXT_HINT_AFTER_MS);
    console.warn('Skyscape: the WebGL context was lost; waiting for the browser to restore it');
  });
  ui.canvas.addEventListener('webglcontextrestored', () => {
    clearTimeout(contextHintTimer);
    ui.contextLost.hidden = true;
    console.log('Skyscape: the WebGL context was restored');
  });

  // ---- Buttons -----------------------------------------------------------------------------

  // A button clicked with the mouse gives its focus back, so that Space and Enter keep flying
  // instead of pressing it again; one pressed from the keyboard (detail 0) keeps its focus.
  function onClick(button, action) {
    button.addEventListener('click', (event) => {
      if (event.detail > 0) button.blur();
      action();
    });
  }

  // ---- Fullscreen (button, F11, double-click on the view) ----------------------------------

  const root = document.documentElement;
  const fullscreenElement = () => document.fullscreenElement || document.webkitFullscreenElement || null;
  const fullscreenEnabled = Boolean(document.fullscreenEnabled || document.webkitFullscreenEnabled);

  function toggleFullscreen() {
    if (!fullscreenEnabled) return;
    // A refusal (no user gesture, a permissions policy) leaves the page as it is, with a notice.
    const refusedFullscreen = (e) => refused('fullscreen', e);
    try {
      if (fullscreenElement()) {
        const result = document.exitFullscreen ? document.exitFullscreen() : document.webkitExitFullscreen();
        if (result) result.catch(refusedFullscreen);
      } else {
        const result = root.requestFullscreen ? root.requestFullscreen() : root.webkitRequestFullscreen();
        if (result) result.catch(refusedFullscreen);
      }
    } catch (e) {
      refusedFullscreen(e);
    }
  }

  function showFullscreenState() {
    const on = fullscreenElement() !== null;
    document.body.dataset.fullscreen = on ? 'on' : 'off';
    ui.fullscreen.setAttribute('aria-pressed', String(on));
    ui.fullscreen.title = on ? 'Leave fullscreen (F11, Esc or double-click)' : 'Fullscreen (F11 or double-click)';
  }

  // The program captures the mouse through the canvas's requestPointerLock (the glue calls it
  // from a later input event, and ignores its promise).
  noticeRefusals(ui.canvas, 'requestPointerLock', 'pointer lock');

  ui.fullscreen.hidden = !fullscreenEnabled;  // e.g. Safari on the iPhone
  onClick(ui.fullscreen, toggleFullscreen);
  ui.canvas.addEventListener('dblclick', toggleFullscreen);
  document.addEventListener('fullscreenchange', showFullscreenState);
  document.addEventListener('webkitfullscreenchange', showFullscreenState);
  showFullscreenState();

  // ---- A link to this place ----------------------------------------------------------------

  const roundTo = (value, digits) => String(Number(value.toFixed(digits)));  // no "-0", no "1.50"

  /* The page's address with the seed, position, heading and time of day the program has now. */
  function linkToHere(s) {
    const heading = ((s.headingDeg % 360) + 360) % 360;
    const query = [
      `seed=${s.seed}`,
      `pos=${s.position.map((v) => roundTo(v, 1)).join(',')}`,
      `heading=${roundTo(heading, 1) === '360' ? '0' : roundTo(heading, 1)}`,
    ];
    if (typeof s.timeOfDay === 'number') query.push(`time=${roundTo(s.timeOfDay, 2)}`);
    if (typeof s.moonAge === 'number') query.push(`moon=${roundTo(s.moonAge, 1)}`);  // the same night sky
    if (typeof s.terrain === 'string') query.push(`terrain=${encodeURIComponent(s.terrain)}`);  // the same world
    return `${location.href.split(/[?#]/)[0]}?${query.join('&')}`;
  }

  let toastTimer = 0;
  function showToast(text) {
    ui.toast.textContent = text;
    ui.toast.hidden = false;
    clearTimeout(toastTimer);
    toastTimer = setTimeout(() => { ui.toast.hidden = true; }, 2500);
  }

  /* Where the clipboard is not available (an insecure origin, a refused permission). */
  function showLinkBox(link, label = 'Copy this link to come back here:') {
    ui.shareLabel.textContent = label;
    ui.shareUrl.value = link;
    ui.share.hidden = false;
    ui.shareUrl.focus();
    ui.shareUrl.select();
  }

  async function copyLink() {
    if (state !== 'running') return;
    const link = linkToHere(Module.skyscapeStats());
    try {
      await navigator.clipboard.writeText(link);
      ui.share.hidden = true;
      showToast('Link copied');
    } catch (e) {
      // Refused, or no clipboard (an insecure origin): the link box is the notice.
      refused('clipboard', e);
      showLinkBox(link);
    }
  }

  onClick(ui.copyLink, copyLink);
  onClick(ui.hudToggle, () => {
    if (state === 'running' && typeof Module._skyscape_cycle_hud === 'function') Module._skyscape_cycle_hud();
  });
  ui.shareClose.addEventListener('click', () => { ui.share.hidden = true; });

  // ---- Sound -----------------------------------------------------------------------------------
  // Browsers start audio only after a gesture: Emscripten's OpenAL resumes its AudioContext at
  // the first key, mouse button or touch on the page. Until then the speaker says "waiting";
  // the program's stats say whether it plays, is muted (M, or this button) or has none ("off":
  // no Web Audio, with a notice from the program).
  let gestured = false;
  for (const type of ['keydown', 'mousedown', 'touchstart']) {
    document.addEventListener(type, () => { gestured = true; }, { capture: true, once: true });
  }
  function showSound(audio) {
    // 'starting': the program opens its speakers at its second frame.
    const shown = (audio === 'playing' && !gestured) || audio === 'starting' ? 'waiting' : audio;
    if (document.body.dataset.sound === shown) return;
    document.body.dataset.sound = shown;
    ui.sound.setAttribute('aria-pressed', String(shown === 'muted'));
    ui.sound.disabled = shown === 'off';
    ui.sound.title = {
      waiting: 'Sound: starts at your first click or key (M mutes)',
      playing: 'Sound on (M mutes)',
      muted: 'Sound muted (M turns it on)',
      off: 'No sound in this browser',
    }[shown] || 'Sound';
  }
  onClick(ui.sound, () => {
    if (state !== 'running' || typeof Module._skyscape_toggle_mute !== 'function') return;
    // Waiting, this click is the gesture that starts the sound: it does not mute it as well.
    if (document.body.dataset.sound !== 'waiting') Module._skyscape_toggle_mute();
  });
  setInterval(() => {
    if (state === 'running') showSound(Module.skyscapeStats().audio);
  }, 250);
  ui.shareUrl.addEventListener('keydown', (event) => {
    if (event.key === 'Escape') ui.share.hidden = true;
  });

  // ---- Touch controls ------------------------------------------------------------------------
  // A stick (bottom left) for pitch and roll that springs back when let go, and a throttle
  // slider (bottom right) that stays where it is put. Pointer events cover fingers, pens and a
  // mouse alike; each control follows the one pointer that pressed it.

  // throttleSet: the slider has been used (until then it leaves the lever where it is).
  const touch = { stickX: 0, stickY: 0, throttle: 0, throttleSet: false, stickHeld: false };
  let touchWanted = matchMedia('(pointer: coarse)').matches;

  function sendTouch() {
    if (state !== 'running' || typeof Module._skyscape_set_touch !== 'function') return;
    const active = touch.stickHeld || touch.throttleSet;
    Module._skyscape_set_touch(touch.stickX, touch.stickY, touch.throttleSet ? touch.throttle : -1, active ? 1 : 0);
  }

  function showTouchControls() {
    touchWanted = true;
    if (state === 'running') ui.touchControls.hidden = false;
  }

  // Until the slider is first used it shows the throttle where it is (the start's trim, or
  // where W / S put aero's lever); from then on it is the lever.
  const showThrottle = (value) => ui.throttle.style.setProperty('--throttle', Math.min(1, Math.max(0, value)).toFixed(3));
  setInterval(() => {
    if (state !== 'running' || ui.touchControls.hidden || touch.throttleSet) return;
    showThrottle(Module.skyscapeStats().throttle);
  }, 250);

  /* Calls move(event) from press to release of one pointer on element, then end(). */
  function followPointer(element, move, end) {
    let pointer = null;
    element.addEventListener('pointerdown', (event) => {
      if (pointer !== null) return;
      pointer = event.pointerId;
      element.setPointerCapture(pointer);
      event.preventDefault();
      move(event);
    });
    element.addEventListener('pointermove', (event) => {
      if (event.pointerId === pointer) move(event);
    });
    const release = (event) => {
      if (event.pointerId !== pointer) return;
      pointer = null;
      end();
    };
    element.addEventListener('pointerup', release);
    element.addEventListener('pointercancel', release);
    element.addEventListener('lostpointercapture', release);
  }

  followPointer(ui.stick, (event) => {
    const box = ui.stick.getBoundingClientRect();
    const reach = box.width / 2;
    let x = (event.clientX - (box.left + reach)) / reach;
    let y = ((box.top + box.height / 2) - event.clientY) / reach;  // up = nose up
    const length = Math.hypot(x, y);
    if (length > 1) {
      x /= length;
      y /= length;
    }
    Object.assign(touch, { stickX: x, stickY: y, stickHeld: true });
    ui.stick.style.setProperty('--stick-x', x.toFixed(3));
    ui.stick.style.setProperty('--stick-y', y.toFixed(3));
    sendTouch();
  }, () => {
    Object.assign(touch, { stickX: 0, stickY: 0, stickHeld: false });
    ui.stick.style.setProperty('--stick-x', '0');
    ui.stick.style.setProperty('--stick-y', '0');
    sendTouch();
  });

  followPointer(ui.throttle, (event) => {
    const box = ui.throttle.getBoundingClientRect();
    const inset = box.width / 2;  // the handle's centre stays inside the track
    const value = 1 - (event.clientY - box.top - inset) / Math.max(1, box.height - 2 * inset);
    touch.throttle = Math.min(1, Math.max(0, value));
    touch.throttleSet = true;
    showThrottle(touch.throttle);
    sendTouch();
  }, () => {});

  // The wheel brakes (B), held while pressed: on the ground after a landing, or before take-off.
  let braking = false;
  const brake = (held) => {
    if (held === braking || state !== 'running' || typeof Module._skyscape_set_brakes !== 'function') return;
    braking = held;
    ui.brakes.classList.toggle('held', held);
    Module._skyscape_set_brakes(held ? 1 : 0);
  };
  followPointer(ui.brakes, () => brake(true), () => brake(false));

  window.addEventListener('touchstart', showTouchControls, { once: true, passive: true });
  window.addEventListener('pointerdown', (event) => {
    if (event.pointerType === 'touch') showTouchControls();
  }, { passive: true });

  // Arrow and page keys would scroll the page (or a page embedding this one) instead of flying.
  // Space scrolls on keypress, so it is stopped there: preventing its keydown would suppress
  // the keypress event that Emscripten's GLFW turns into character input.
  const SCROLL_KEYS = new Set(['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight',
    'PageUp', 'PageDown', 'Home', 'End']);
  const isFormControl = (target) => target instanceof Element &&
    (target.closest('button, input, select, textarea, [contenteditable]') !== null);
  window.addEventListener('keydown', (event) => {
    if (SCROLL_KEYS.has(event.key) && !isFormControl(event.target)) event.preventDefault();
    // F11 would make the browser window fullscreen; the page's fullscreen has Esc to leave it.
    if (event.key === 'F11' && fullscreenEnabled) {
      event.preventDefault();
      if (!event.repeat) toggleFullscreen();
    }
  });
  window.addEventListener('keypress', (event) => {
    if (event.key === ' ' && !isFormControl(event.target)) event.preventDefault();
  });
  // Keys typed into a text field (the link box) are typing, not flying: the program is told
  // while one has focus (Ctrl+C there must not switch the view).
  const isTextField = (target) => target instanceof Element && target.matches('input, textarea, [contenteditable]');
  const keyboardToTheApp = (toTheApp) => {
    if (state === 'running' && typeof Module._skyscape_set_keyboard === 'function') Module._skyscape_set_keyboard(toTheApp ? 1 : 0);
  };
  document.addEventListener('focusin', (event) => { if (isTextField(event.target)) keyboardToTheApp(false); });
  document.addEventListener('focusout', (event) => { if (isTextField(event.target)) keyboardToTheApp(true); });

  // ---- Start -----------------------------------------------------------------------------

  // The compiled program (start() settles it); instantiateWasm waits for it.
  let settleWasm;
  const wasmModule = new Promise((resolve, reject) => { settleWasm = { resolve, reject }; });

  async function start() {
    const missing = missingFeature();
    if (missing) {
      showFatal(missing.title, '', missing.hint);
      return;
    }
    performance.mark('skyscape:checked');
    phase = 'downloading';
    let response;
    try {
      try {
        response = await request(WASM_URL);
      } catch (e) {
        // A build made without the threaded variant: fall back to the single-thread page.
        if (!(THREADED && e instanceof LoadError && e.status === 404)) throw e;
        console.info(`${WASM_URL} is not there; loading the single-thread build`);
        WASM_URL = 'skyscape.wasm';
        GLUE_URL = 'skyscape.js';
        response = await request(WASM_URL);
      }
    } catch (e) {
      showLoadFailure(e);
      return;
    }
    loadGlue();  // beside the download: its own download and start overlap the compilation
    try {
      settleWasm.resolve(await downloadAndCompile(response, WASM_URL));
    } catch (e) {
      settleWasm.reject(e);
      if (e instanceof LoadError) showLoadFailure(e);
      else showCrash(e);  // phase 'compiling': the file is no WebAssembly, or a policy forbids it
    }
  }

  function showLoadFailure(e) {
    if (e instanceof LoadError) showFatal(e.title, e.message, e.hint);
    else showFatal(`Could not download ${WASM_URL}`, describe(e), 'Reload the page to try again.');
  }

  start().catch(showCrash);
})();
