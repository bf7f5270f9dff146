cmake_minimum_required(VERSION 3.20)
project(Skyscape VERSION 0.1.0 LANGUAGES CXX)

# Layout of the build, one target per layer (arrows point one way):
#   skyscape_core    noise, terrain, flight, camera, settings: no GL, no window; tested everywhere
#   skyscape_render  the only code that calls GL
#   skyscape_platform one file per target (desktop GLFW + GL 3.3 core, web Emscripten + WebGL2)
#   skyscape         the app: wires them together with the ImGui HUD
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SKYSCAPE_BUILD_APP "Build the app (needs GLFW and GL or Emscripten)" ON)
option(SKYSCAPE_BUILD_TESTS "Build the unit tests and benchmark" ON)
option(SKYSCAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKYSCAPE_TSAN "Build with ThreadSanitizer (./skyscape.sh tsan)" OFF)
# The page comes in two builds: without threads (any static host) and with worker threads for
# terrain (loaded when the page is cross-origin isolated). A web build makes the second one as
# a nested build of this project with SKYSCAPE_WEB_THREADS=ON.
option(SKYSCAPE_WEB_THREADS "Web: build the worker-thread variant (skyscape-mt)" OFF)
option(SKYSCAPE_WEB_THREADED_VARIANT "Web: also build the worker-thread variant of the page" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The same world bit for bit on every target: IEEE double everywhere, no fused multiply-add
# contraction, no fast-math. (x86-64 SSE2 and wasm both evaluate double exactly as written.)
if(MSVC)
  add_compile_options(/fp:precise /W4)
else()
  add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic)
endif()

if(EMSCRIPTEN AND SKYSCAPE_WEB_THREADS)
  add_compile_options(-pthread)  # every object: shared memory and atomics
  add_link_options(-pthread)
endif()

if(SKYSCAPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SKYSCAPE_TSAN)
  if(SKYSCAPE_SANITIZE)
    message(FATAL_ERROR "SKYSCAPE_TSAN and SKYSCAPE_SANITIZE cannot be combined (ThreadSanitizer excludes AddressSanitizer)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(cmake/Dependencies.cmake)

# Terrain worker threads of the page's threaded build: the pthread pool is made this size at
# start-up, and the platform layer starts as many workers (so does its benchmark's pool).
set(SKYSCAPE_WEB_WORKERS 2)

add_subdirectory(src)
if(SKYSCAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(EMSCRIPTEN AND SKYSCAPE_WEB_THREADS)
  include(tests/benchmark.cmake)  # the threaded page's build: its benchmark, built only when asked for
endif()
