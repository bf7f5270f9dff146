#!/usr/bin/env bash
# Skyscape's entry script.
#   ./skyscape.sh play [--native] [--port N] [-- ARGS]   build and serve the page (or run the desktop binary)
#   ./skyscape.sh test                        install what is missing, build both targets, run every test
#   ./skyscape.sh bench                       terrain generator (native and WebAssembly) and page size/start-up
#   ./skyscape.sh shots [--only a,b]          render the README's pictures of the worlds into docs/worlds (both targets)
#   ./skyscape.sh tsan                        ThreadSanitizer over the unit tests and a flight that changes the world
#   ./skyscape.sh soak                        30 simulated minutes at a 100 km view, the memory sampled
#   ./skyscape.sh build [native|web|native-debug|native-tsan]
set -uo pipefail
root=$(cd "$(dirname "$0")" && pwd)
cd "$root"
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"  # Debian's em++ needs its node modules

usage() {
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
}

die() { echo "skyscape.sh: $*" >&2; exit 1; }

deps() { "$root/scripts/install-deps.sh" || die "installing dependencies failed"; }

build() {  # build PRESET [TARGET...]: everything, or only the targets named
  local preset=$1; shift
  [ -f "build/$preset/CMakeCache.txt" ] || cmake --preset "$preset" || die "configuring $preset failed"
  local targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  cmake --build --preset "$preset" "${targets[@]}" || die "building $preset failed"
}

# Runs a command with a virtual X display when there is no display (CI, ssh).
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; return; fi
  local n=95
  while [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ]; do n=$((n + 1)); done
  Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
  local xvfb=$!
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
  DISPLAY=":$n" "$@"
  local rc=$?
  kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null
  return $rc
}

cmd_play() {
  local native=0 args=() port=${SKYSCAPE_PORT:-8080}
  while [ $# -gt 0 ]; do
    case "$1" in
      --native) native=1 ;;
      --port) [ $# -ge 2 ] || die "--port needs a number"; port=$2; shift ;;
      --port=*) port=${1#--port=} ;;
      --) shift; args+=("$@"); break ;;
      *) args+=("$1") ;;
    esac
    shift
  done
  [[ "$port" =~ ^[0-9]+$ ]] && [ "$port" -ge 1 ] && [ "$port" -le 65535 ] || die "--port expects a port number 1..65535, not '$port'"
  deps
  # Only what is played is built (the tests and the benchmark are built by 'test').
  if [ $native -eq 1 ]; then
    build native skyscape
    echo "Starting the desktop build (F1 for help)"
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      exec build/native/src/skyscape "${args[@]}"
    fi
    echo "(no display found: running under a virtual one; pass --frames N --screenshot FILE.png to see it)"
    with_display build/native/src/skyscape "${args[@]}"
    exit $?
  fi
  build web skyscape skyscape_mt skyscape_shell
  echo "Open http://127.0.0.1:$port/ in a browser (Ctrl-C stops the server)"
  exec node web/serve.mjs --dir build/web/dist --port "$port"
}

# Counts "N passed, M failed" from each suite and prints the total last.
passed=0 failed=0 skipped=0
count() {  # count LOGFILE: adds the suite's figures, from CTest's or our runners' closing line
  local log=$1 line p f t
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1)
  if [ -n "$line" ]; then
    f=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
    t=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<<"$line")
    local s
    s=$(grep -cE '^[[:space:]]*[0-9]+ - .*\(Skipped\)$' "$log")  # CTest counts a skipped test as passed
    passed=$((passed + t - f - s)); failed=$((failed + f)); skipped=$((skipped + s)); return
  fi
  line=$(grep -E '[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
  if [ -n "$line" ]; then
    p=$(grep -oE '[0-9]+ passed' <<<"$line" | grep -oE '[0-9]+')
    f=$(grep -oE '[0-9]+ failed' <<<"$line" | grep -oE '[0-9]+')
    passed=$((passed + p)); failed=$((failed + f)); return
  fi
  failed=$((failed + 1))  # the suite did not even report: count it as one failure
}

suite() {  # suite NAME COMMAND...: runs one suite, shows its output, records its figures
  local name=$1; shift
  local log="build/test-logs/$name.log"
  echo "== $name"
  "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  count "$log"
  [ "$rc" -eq 0 ] || { echo "== $name FAILED (exit $rc)"; suites_failed+=("$name"); }
}

cmd_test() {
  deps
  mkdir -p build/test-logs
  suites_failed=()
  local t0=$SECONDS
  build native; local native_s=$((SECONDS - t0)); t0=$SECONDS
  build web; local web_s=$((SECONDS - t0)); t0=$SECONDS
  build native-debug; local debug_s=$((SECONDS - t0))
  echo "build times: native ${native_s}s, web ${web_s}s, native-debug ${debug_s}s"
  suite unit-native ctest --preset native
  suite unit-sanitizers ctest --preset native-debug
  suite unit-wasm ctest --preset web
  suite desktop-e2e node tests/e2e/desktop_test.mjs --binary build/native/src/skyscape --out build/native/e2e
  suite server-e2e node tests/e2e/server_test.mjs
  suite page-e2e node tests/e2e/page_test.mjs --dist build/web/dist --out build/web/e2e
  suite image-e2e node tests/e2e/image_test.mjs --binary build/native/src/skyscape --dist build/web/dist --out build/image-e2e
  suite replay-e2e node tests/e2e/replay_test.mjs --binary build/native/src/skyscape --dist build/web/dist --out build/replay-e2e
  if [ ${#suites_failed[@]} -gt 0 ]; then
    echo "failed suites: ${suites_failed[*]}"
  fi
  echo "skyscape tests: $passed passed, $failed failed, $skipped skipped"
  [ ${#suites_failed[@]} -eq 0 ] && [ "$failed" -eq 0 ]
}

cmd_bench() {
  deps
  build native
  build web
  echo "== terrain generator, native"
  build/native/tests/skyscape-bench || die "native benchmark failed"
  echo "== terrain generator, WebAssembly (Node)"
  node --no-experimental-fetch build/web/tests/skyscape-bench.js || die "wasm benchmark failed"
  echo "== tile builder with worker threads, the threaded page's build (WebAssembly threads under Node)"
  if [ -f build/web/threads/CMakeCache.txt ]; then
    cmake --build build/web/threads --target skyscape-bench || die "building the threaded benchmark failed"
    node --no-experimental-fetch build/web/threads/skyscape-bench.js --throughput || die "threaded wasm benchmark failed"
  else
    echo "(no threaded page's build here: skipped)"
  fi
  echo "== far view frames, desktop (--lod on; the software renderer where there is no GPU)"
  with_display node tests/bench/lod_frames.mjs --binary build/native/src/skyscape || die "far view benchmark failed"
  echo "== page"
  with_display node tests/e2e/page_bench.mjs --dist build/web/dist --binary build/native/src/skyscape || die "page benchmark failed"
}

# The README's pictures (scripts/docs_shots.mjs): the same places from the desktop binary, on a
# virtual display where there is none, and from the page in headless Chromium. Not part of 'test'.
cmd_shots() {
  deps
  build native skyscape
  build web skyscape skyscape_mt skyscape_shell
  with_display node scripts/docs_shots.mjs --binary build/native/src/skyscape --dist build/web/dist --out docs/worlds "$@" ||
    die "rendering the pictures failed"
}

# ThreadSanitizer (the native-tsan preset) over the unit tests, then over the desktop binary
# flying tests/tsan/flight.txt: the tile workers, the air's bake thread and the sound while the
# world, the view, the air, the shadows and the trees change under them. Any race stops it (exit
# 66) with both stacks. Not part of 'test': its build takes about 10 minutes here, its run 3.
cmd_tsan() {
  deps
  build native-tsan skyscape skyscape_unit_tests
  export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=$root/tests/tsan/suppressions.txt"
  echo "== unit tests under ThreadSanitizer"
  build/native-tsan/tests/skyscape_unit_tests --gtest_brief=1 || die "the unit tests failed under ThreadSanitizer"
  echo "== the desktop binary's flight under ThreadSanitizer (tests/tsan/flight.txt)"
  local out="build/native-tsan/flight"
  mkdir -p "$out"
  with_display build/native-tsan/src/skyscape --width 320 --height 180 --dt 0.1 --frames 400 --volume 50 \
    --audio-out "$out/flight.wav" --script tests/tsan/flight.txt --stats "$out/stats.json" ||
    die "the flight failed under ThreadSanitizer (exit $?)"
  echo "tsan: no races in the unit tests or the flight ($out/stats.json)"
}

# The soak (tests/bench/soak.mjs): figures, not a test.
cmd_soak() {
  deps
  build native skyscape
  with_display node tests/bench/soak.mjs --binary build/native/src/skyscape --out build/native/soak "$@" || die "the soak failed"
}

case "${1:-}" in
  play) shift; cmd_play "$@" ;;
  test) shift; cmd_test "$@" ;;
  bench) shift; cmd_bench "$@" ;;
  shots) shift; cmd_shots "$@" ;;
  tsan) shift; cmd_tsan "$@" ;;
  soak) shift; cmd_soak "$@" ;;
  build) shift; deps; build "${1:-native}" ;;
  -h|--help|help) usage ;;
  *) usage >&2; exit 2 ;;
esac
