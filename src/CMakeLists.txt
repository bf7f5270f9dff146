# Core: no GL, no window. Built for every target, tests included.
add_library(skyscape_core STATIC
  core/camera.cpp
  core/chase_camera.cpp
  core/flight_model.cpp
  core/input_script.cpp
  core/frustum.cpp
  core/noise.cpp
  core/settings.cpp
  core/sky_model.cpp
  core/stats.cpp
  core/terrain.cpp
  core/terrain_colour.cpp
  core/tile_builder.cpp
  core/tile_streamer.cpp)
target_include_directories(skyscape_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skyscape_core PUBLIC skyscape_glm)
if(EMSCRIPTEN)
  target_compile_definitions(skyscape_core PUBLIC SKYSCAPE_HAS_THREADS=0)  # no pthreads in this build
else()
  find_package(Threads REQUIRED)
  target_link_libraries(skyscape_core PUBLIC Threads::Threads)
  target_compile_definitions(skyscape_core PUBLIC SKYSCAPE_HAS_THREADS=1)
endif()

if(NOT SKYSCAPE_BUILD_APP)
  return()
endif()

# Shaders are written once in shaders/ and embedded into the binary at build time.
set(SKYSCAPE_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/terrain.vert
  ${PROJECT_SOURCE_DIR}/shaders/terrain.frag)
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
  render/frame.cpp
  render/imgui_renderer.cpp
  render/shader_program.cpp
  render/terrain_renderer.cpp
  ${SKYSCAPE_EMBEDDED_SHADERS})
target_link_libraries(skyscape_render PUBLIC skyscape_core skyscape_imgui)
if(NOT EMSCRIPTEN)
  target_link_libraries(skyscape_render PUBLIC PkgConfig::EPOXY)
endif()

# Platform: one implementation per target behind platform/platform.h.
if(EMSCRIPTEN)
  add_library(skyscape_platform STATIC platform/platform_web.cpp)
else()
  add_library(skyscape_platform STATIC platform/platform_desktop.cpp)
  target_include_directories(skyscape_platform SYSTEM PRIVATE ${SKYSCAPE_STB_DIR})
endif()
target_link_libraries(skyscape_platform PUBLIC skyscape_core skyscape_imgui skyscape_render)

# The app.
add_executable(skyscape
  app/main.cpp
  app/app.cpp
  app/controls.cpp
  app/world_terrain.cpp
  app/hud.cpp)
target_link_libraries(skyscape PRIVATE skyscape_platform skyscape_render skyscape_imgui skyscape_core)

if(EMSCRIPTEN)
  target_link_options(skyscape PRIVATE
    -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=64MB
    -sENVIRONMENT=web
    -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_skyscape_stats_json,_skyscape_set_touch,_skyscape_run_script
    -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8
    -sDYNAMIC_EXECUTION=0  # no eval: the page's Content-Security-Policy forbids it
    -sFILESYSTEM=0
    -sEXIT_RUNTIME=0
    -sDISABLE_EXCEPTION_CATCHING=1
    $<$<CONFIG:Release>:-O3>
    --closure=0)
  # The page: our own shell next to skyscape.js and skyscape.wasm (web/serve.mjs is the
  # development server, not part of the page).
  file(GLOB SKYSCAPE_WEB_FILES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/web/*.html ${PROJECT_SOURCE_DIR}/web/*.css
    ${PROJECT_SOURCE_DIR}/web/*.svg ${PROJECT_SOURCE_DIR}/web/*.js)
  set(SKYSCAPE_DIST ${CMAKE_BINARY_DIR}/dist)
  add_custom_command(TARGET skyscape POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SKYSCAPE_DIST}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE_DIR:skyscape>/skyscape.js $<TARGET_FILE_DIR:skyscape>/skyscape.wasm ${SKYSCAPE_DIST}
    COMMAND ${CMAKE_COMMAND} -E copy ${SKYSCAPE_WEB_FILES} ${SKYSCAPE_DIST}
    COMMENT "Assembling the page in ${SKYSCAPE_DIST}")
endif()
