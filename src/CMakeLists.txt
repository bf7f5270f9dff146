# Core: no GL, no window. Built for every target, tests included.
add_library(skyscape_core STATIC
  core/audio/flight_sound.cpp
  core/audio/wav.cpp
  core/config/settings.cpp
  core/input/bindings.cpp
  core/io/file_read.cpp
  core/io/file_write.cpp
  core/io/number_text.cpp
  core/io/quote.cpp
  core/input/controls.cpp
  core/flight/aircraft_mesh.cpp
  core/flight/aerodynamics.cpp
  core/flight/chase_camera.cpp
  core/flight/flight_instruments.cpp
  core/flight/flight_model.cpp
  core/input/input_script.cpp
  core/input/keys.cpp
  core/math/camera.cpp
  core/math/frustum.cpp
  core/math/noise.cpp
  core/math/portable.cpp
  core/report/frame_report.cpp
  core/report/heap.cpp
  core/report/startup_log.cpp
  core/report/landing_records.cpp
  core/report/stats.cpp
  core/sim/replay.cpp
  core/sim/simulation.cpp
  core/sim/world_ties.cpp
  core/sky/air_tables.cpp
  core/sky/atmosphere.cpp
  core/sky/night.cpp
  core/sky/shadow_cascades.cpp
  core/sky/sky_cubemap.cpp
  core/sky/sky_model.cpp
  core/terrain/airfields.cpp
  core/terrain/approach.cpp
  core/terrain/classic_kernel.cpp
  core/terrain/classic_kernel_scalar.cpp
  core/terrain/continents.cpp
  core/terrain/continents_kernel.cpp
  core/terrain/continents_kernel_scalar.cpp
  core/terrain/erosion.cpp
  core/terrain/forest.cpp
  core/terrain/heightmap.cpp
  core/terrain/lod_selection.cpp
  core/terrain/runway_lights.cpp
  core/terrain/terrain.cpp
  core/terrain/terrain_colour.cpp
  core/terrain/terrain_pipeline.cpp
  core/terrain/tile_builder.cpp
  core/terrain/tile_streamer.cpp
  core/terrain/tile_texels.cpp
  core/terrain/tree_mesh.cpp
  core/terrain/view_range.cpp
  core/terrain/world_map.cpp)
target_include_directories(skyscape_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The tile kernels per instruction set (core/terrain/classic_kernel.h, continents_kernel.h). x86-64: SSE2 (the
# baseline) and AVX2, which only its own files are compiled for (no -mfma: no fused multiply-add)
# and which runs only where the CPU has it. WebAssembly: SIMD128, which the page checks for
# before it loads (web/skyscape-shell.js).
if(EMSCRIPTEN)
  target_sources(skyscape_core PRIVATE core/terrain/classic_kernel_simd128.cpp core/terrain/continents_kernel_simd128.cpp)
  set_source_files_properties(core/terrain/classic_kernel_simd128.cpp core/terrain/continents_kernel_simd128.cpp
                              PROPERTIES COMPILE_OPTIONS -msimd128)
  target_compile_definitions(skyscape_core PRIVATE SKYSCAPE_SIMD_WASM=1)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(skyscape_core PRIVATE core/terrain/classic_kernel_sse2.cpp core/terrain/classic_kernel_avx2.cpp
                                       core/terrain/continents_kernel_sse2.cpp core/terrain/continents_kernel_avx2.cpp)
  set_source_files_properties(core/terrain/classic_kernel_avx2.cpp core/terrain/continents_kernel_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(skyscape_core PRIVATE SKYSCAPE_SIMD_X86=1)
endif()
target_link_libraries(skyscape_core PUBLIC skyscape_glm)
if(EMSCRIPTEN AND NOT SKYSCAPE_WEB_THREADS)
  target_compile_definitions(skyscape_core PUBLIC SKYSCAPE_HAS_THREADS=0)  # no pthreads in this build
elseif(EMSCRIPTEN)
  target_compile_definitions(skyscape_core PUBLIC SKYSCAPE_HAS_THREADS=1)
else()
  find_package(Threads REQUIRED)
  target_link_libraries(skyscape_core PUBLIC Threads::Threads)
  target_compile_definitions(skyscape_core PUBLIC SKYSCAPE_HAS_THREADS=1)
endif()

if(NOT SKYSCAPE_BUILD_APP)
  return()
endif()

# SKYSCAPE_WEB_WORKERS (the top-level CMakeLists.txt): the threaded page's terrain workers.
# Shaders are written once in shaders/ and embedded into the binary at build time.
set(SKYSCAPE_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/aircraft.vert
  ${PROJECT_SOURCE_DIR}/shaders/aircraft.frag
  ${PROJECT_SOURCE_DIR}/shaders/lit_surface.glsl
  ${PROJECT_SOURCE_DIR}/shaders/runway_lights.vert
  ${PROJECT_SOURCE_DIR}/shaders/runway_lights.frag
  ${PROJECT_SOURCE_DIR}/shaders/shadow_depth.frag
  ${PROJECT_SOURCE_DIR}/shaders/sky.vert
  ${PROJECT_SOURCE_DIR}/shaders/sky.frag
  ${PROJECT_SOURCE_DIR}/shaders/surface_noise.glsl
  ${PROJECT_SOURCE_DIR}/shaders/terrain.vert
  ${PROJECT_SOURCE_DIR}/shaders/terrain.frag
  ${PROJECT_SOURCE_DIR}/shaders/tree.vert
  ${PROJECT_SOURCE_DIR}/shaders/tree.frag
  ${PROJECT_SOURCE_DIR}/shaders/tree_card.vert
  ${PROJECT_SOURCE_DIR}/shaders/tree_card.frag
  ${PROJECT_SOURCE_DIR}/shaders/tree_depth.glsl)
set(SKYSCAPE_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
string(REPLACE ";" "|" SKYSCAPE_SHADER_LIST "${SKYSCAPE_SHADERS}")  # one argument on the command line
add_custom_command(
  OUTPUT ${SKYSCAPE_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SKYSCAPE_EMBEDDED_SHADERS} "-DINPUTS=${SKYSCAPE_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${SKYSCAPE_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# Render: the only code that calls GL.
add_library(skyscape_render STATIC
  render/aerial_textures.cpp
  render/aircraft_renderer.cpp
  render/frame.cpp
  render/imgui_renderer.cpp
  render/lighting.cpp
  render/map_texture.cpp
  render/runway_light_renderer.cpp
  render/scene_renderer.cpp
  render/shader_program.cpp
  render/shadow_maps.cpp
  render/sky_renderer.cpp
  render/terrain_renderer.cpp
  render/tree_renderer.cpp
  ${SKYSCAPE_EMBEDDED_SHADERS})
target_link_libraries(skyscape_render PUBLIC skyscape_core skyscape_imgui)
if(NOT EMSCRIPTEN)
  target_link_libraries(skyscape_render PUBLIC PkgConfig::EPOXY)
endif()

# Platform: one implementation per target behind platform/platform.h.
if(EMSCRIPTEN)
  add_library(skyscape_platform STATIC platform/platform_web.cpp platform/glfw_window.cpp platform/audio_output.cpp)
  target_link_options(skyscape_platform PUBLIC -lopenal)  # Emscripten's OpenAL, over Web Audio
  target_compile_definitions(skyscape_platform PRIVATE
    SKYSCAPE_WEB_WORKERS=$<IF:$<BOOL:${SKYSCAPE_WEB_THREADS}>,${SKYSCAPE_WEB_WORKERS},0>)
else()
  add_library(skyscape_platform STATIC platform/platform_desktop.cpp platform/glfw_window.cpp platform/grey_png.cpp
                                       platform/audio_output.cpp)
  target_include_directories(skyscape_platform SYSTEM PRIVATE ${SKYSCAPE_STB_DIR})
  target_link_libraries(skyscape_platform PRIVATE PNG::PNG)  # the heightmap export (the page has none)
  target_link_libraries(skyscape_platform PRIVATE PkgConfig::OPENAL)  # OpenAL Soft: the speakers and the loopback
endif()
target_link_libraries(skyscape_platform PUBLIC skyscape_core skyscape_imgui)

# The app.
add_executable(skyscape
  app/main.cpp
  app/app.cpp
  app/heightmap_export.cpp
  app/hud.cpp
  app/map_window.cpp
  app/flight_map.cpp
  app/flight_world.cpp
  app/outputs.cpp
  app/sound.cpp
  app/air_baker.cpp
  app/streaming_watch.cpp
  app/replays.cpp
  app/report_parts.cpp
  app/settings_keeper.cpp
  app/shadow_pass.cpp
  app/landing_log.cpp
  app/start_panel.cpp)
target_link_libraries(skyscape PRIVATE skyscape_platform skyscape_render skyscape_imgui skyscape_core)
if(EMSCRIPTEN)
  # For the page's download budget, as ImGui's: the app's wiring, its HUD and windows, and the
  # core's settings, input, reports, recordings, the one plane's flight and meshes, the cascades'
  # and the view's set-up run once a frame, a fixed step or a run, not once a vertex or a sample:
  # built for size (the terrain, the air's bakes and the sound stay -O3).
  target_compile_options(skyscape PRIVATE $<$<CONFIG:Release>:-Os>)
  set_source_files_properties(core/config/settings.cpp core/input/bindings.cpp core/input/input_script.cpp
                              core/report/frame_report.cpp core/report/stats.cpp core/report/landing_records.cpp
                              core/io/quote.cpp core/io/number_text.cpp core/sim/replay.cpp core/sim/world_ties.cpp
                              core/sim/simulation.cpp core/input/controls.cpp core/flight/chase_camera.cpp
                              core/flight/flight_model.cpp core/flight/aerodynamics.cpp core/flight/aircraft_mesh.cpp
                              core/flight/flight_instruments.cpp core/terrain/tree_mesh.cpp core/terrain/approach.cpp
                              core/terrain/runway_lights.cpp core/report/heap.cpp core/report/startup_log.cpp
                              core/terrain/view_range.cpp core/sky/night.cpp core/sky/shadow_cascades.cpp
                              core/terrain/terrain_pipeline.cpp
                              PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-Os>)
endif()

if(EMSCRIPTEN)
  target_link_options(skyscape PRIVATE
    -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=64MB
    $<IF:$<BOOL:${SKYSCAPE_WEB_THREADS}>,-sENVIRONMENT=web$<COMMA>worker,-sENVIRONMENT=web>
    -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_skyscape_stats_json,_skyscape_set_touch,_skyscape_set_keyboard,_skyscape_cycle_hud,_skyscape_toggle_mute,_skyscape_set_brakes,_skyscape_run_script,_skyscape_link_flight
    -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8,abort,callMain
    -sDYNAMIC_EXECUTION=0  # no eval: the page's Content-Security-Policy forbids it
    -sFILESYSTEM=0
    -sEXIT_RUNTIME=0
    -sDISABLE_EXCEPTION_CATCHING=1
    # For the page's download budget: emmalloc (a quarter of dlmalloc's code), and no glue for
    # what the program never uses (GL error tracking in JS, longjmp, errno from JS calls).
    -sMALLOC=emmalloc
    -sGL_TRACK_ERRORS=0
    -sSUPPORT_LONGJMP=0
    -sSUPPORT_ERRNO=0
    # Binaryen's link-time pass for size (the code is compiled with -O3): 6 kB gzipped off, and
    # the WebAssembly benchmark's tiles no slower (docs/performance.md#the-page).
    $<$<CONFIG:Release>:-Os>
    --closure=0)
  set(SKYSCAPE_DIST ${CMAKE_BINARY_DIR}/dist CACHE PATH "Where the page is assembled")
  if(SKYSCAPE_WEB_THREADS)
    # Terrain workers and one for the air's bakes (app/air_baker.h): a pool made at start-up, so
    # threads start without waiting for the browser's event loop. Loaded by the page only when
    # it is cross-origin isolated.
    set_target_properties(skyscape PROPERTIES OUTPUT_NAME skyscape-mt)
    math(EXPR SKYSCAPE_WEB_POOL "${SKYSCAPE_WEB_WORKERS} + 1")
    target_link_options(skyscape PRIVATE -sPTHREAD_POOL_SIZE=${SKYSCAPE_WEB_POOL} -sMAXIMUM_MEMORY=1GB)
    add_custom_command(TARGET skyscape POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E make_directory ${SKYSCAPE_DIST}
      COMMAND ${CMAKE_COMMAND} -E copy skyscape-mt.js skyscape-mt.wasm ${SKYSCAPE_DIST}
      # Emscripten before 3.1.58 writes the pthread worker as a file of its own.
      COMMAND ${CMAKE_COMMAND} -DFILE=skyscape-mt.worker.js -DTO=${SKYSCAPE_DIST} -P ${PROJECT_SOURCE_DIR}/cmake/CopyIfExists.cmake
      WORKING_DIRECTORY $<TARGET_FILE_DIR:skyscape>
      COMMENT "Adding the worker-thread page to ${SKYSCAPE_DIST}")
    return()
  endif()
  # The page: our own shell next to skyscape.js and skyscape.wasm (web/serve.mjs is the
  # development server, not part of the page).
  file(GLOB SKYSCAPE_WEB_FILES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/web/*.html ${PROJECT_SOURCE_DIR}/web/*.css
    ${PROJECT_SOURCE_DIR}/web/*.svg ${PROJECT_SOURCE_DIR}/web/*.js)
  add_custom_command(TARGET skyscape POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SKYSCAPE_DIST}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE_DIR:skyscape>/skyscape.js $<TARGET_FILE_DIR:skyscape>/skyscape.wasm ${SKYSCAPE_DIST}
    COMMENT "Assembling the page in ${SKYSCAPE_DIST}")
  # The shell files are copied whenever one of them changes, with or without a relink.
  set(SKYSCAPE_WEB_STAMP ${CMAKE_CURRENT_BINARY_DIR}/web-files.stamp)
  add_custom_command(
    OUTPUT ${SKYSCAPE_WEB_STAMP}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SKYSCAPE_DIST}
    COMMAND ${CMAKE_COMMAND} -E copy ${SKYSCAPE_WEB_FILES} ${SKYSCAPE_DIST}
    COMMAND ${CMAKE_COMMAND} -E touch ${SKYSCAPE_WEB_STAMP}
    DEPENDS ${SKYSCAPE_WEB_FILES}
    COMMENT "Copying the page's shell to ${SKYSCAPE_DIST}")
  add_custom_target(skyscape_shell ALL DEPENDS ${SKYSCAPE_WEB_STAMP})
  if(SKYSCAPE_WEB_THREADED_VARIANT)
    include(ExternalProject)
    cmake_host_system_information(RESULT SKYSCAPE_CORES QUERY NUMBER_OF_LOGICAL_CORES)
    ExternalProject_Add(skyscape_mt
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${CMAKE_BINARY_DIR}/threads
      CMAKE_ARGS
        -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
        -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
        -DSKYSCAPE_WEB_THREADS=ON
        -DSKYSCAPE_BUILD_TESTS=OFF
        -DSKYSCAPE_DIST=${SKYSCAPE_DIST}
        -DSKYSCAPE_IMGUI_DIR=${SKYSCAPE_IMGUI_DIR}
        -DSKYSCAPE_GLM_DIR=${SKYSCAPE_GLM_DIR}
      BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --target skyscape --parallel ${SKYSCAPE_CORES}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      USES_TERMINAL_BUILD ON)
    add_dependencies(skyscape_mt skyscape)  # after the single-thread page, into the same folder
  endif()
endif()
