# Finds Skyscape's dependencies through CMake, with cache variables to point elsewhere
# (emsdk, Homebrew, vcpkg...). Debian's locations are only fallbacks.

# GLM (header-only). An Emscripten build must not see the host's /usr/include (its libc
# headers would shadow Emscripten's), so the glm folder is linked into a folder of its own.
find_path(SKYSCAPE_GLM_DIR glm/glm.hpp
  HINTS ENV GLM_ROOT
  PATHS /usr/include /usr/local/include /opt/homebrew/include
  NO_CMAKE_FIND_ROOT_PATH
  DOC "Folder holding glm/glm.hpp")
if(NOT SKYSCAPE_GLM_DIR)
  message(FATAL_ERROR "GLM not found: install libglm-dev or set -DSKYSCAPE_GLM_DIR=<folder holding glm/>")
endif()
set(SKYSCAPE_GLM_ISOLATED "${CMAKE_BINARY_DIR}/glm-include")
if(NOT EXISTS "${SKYSCAPE_GLM_ISOLATED}/glm")
  file(MAKE_DIRECTORY "${SKYSCAPE_GLM_ISOLATED}")
  file(CREATE_LINK "${SKYSCAPE_GLM_DIR}/glm" "${SKYSCAPE_GLM_ISOLATED}/glm" SYMBOLIC COPY_ON_ERROR)
endif()
add_library(skyscape_glm INTERFACE)
target_include_directories(skyscape_glm SYSTEM INTERFACE "${SKYSCAPE_GLM_ISOLATED}")
target_compile_definitions(skyscape_glm INTERFACE GLM_ENABLE_EXPERIMENTAL)

if(SKYSCAPE_BUILD_APP)
  # Dear ImGui: one version (1.86, Debian's) built from source for both targets.
  set(_sky_imgui_default "${PROJECT_SOURCE_DIR}/build/deps/imgui")
  if(DEFINED ENV{SKYSCAPE_IMGUI_DIR})
    set(_sky_imgui_default "$ENV{SKYSCAPE_IMGUI_DIR}")
  endif()
  set(SKYSCAPE_IMGUI_DIR "${_sky_imgui_default}" CACHE PATH
      "Dear ImGui source tree (imgui.cpp, backends/); scripts/install-deps.sh fetches it")
  if(NOT EXISTS "${SKYSCAPE_IMGUI_DIR}/imgui.cpp")
    message(FATAL_ERROR "Dear ImGui sources not found in ${SKYSCAPE_IMGUI_DIR}: run scripts/install-deps.sh "
                        "or set -DSKYSCAPE_IMGUI_DIR=<imgui source tree>")
  endif()
  add_library(skyscape_imgui STATIC
    ${SKYSCAPE_IMGUI_DIR}/imgui.cpp ${SKYSCAPE_IMGUI_DIR}/imgui_draw.cpp
    ${SKYSCAPE_IMGUI_DIR}/imgui_tables.cpp ${SKYSCAPE_IMGUI_DIR}/imgui_widgets.cpp
    ${SKYSCAPE_IMGUI_DIR}/backends/imgui_impl_glfw.cpp
    ${SKYSCAPE_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp)
  target_include_directories(skyscape_imgui SYSTEM PUBLIC ${SKYSCAPE_IMGUI_DIR} ${SKYSCAPE_IMGUI_DIR}/backends)
  # The demo window is not shipped; keep the page small.
  target_compile_definitions(skyscape_imgui PUBLIC IMGUI_DISABLE_DEMO_WINDOWS IMGUI_DISABLE_DEBUG_TOOLS)
  target_compile_options(skyscape_imgui PRIVATE -w)
  if(SKYSCAPE_SANITIZE)
    # ImGui's GL loader indexes past a table on purpose; the sanitizers are for our code.
    target_compile_options(skyscape_imgui PRIVATE -fno-sanitize=undefined)
  endif()

  if(EMSCRIPTEN)
    # The HUD is not where the page spends its time: ImGui is built for size, which leaves the
    # page room under its download budget.
    target_compile_options(skyscape_imgui PRIVATE $<$<CONFIG:Release>:-Os>)
    # Emscripten's built-in GLFW 3 emulation and WebGL2 (no ports are downloaded).
    target_link_options(skyscape_imgui PUBLIC -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
  else()
    find_package(glfw3 3.3 REQUIRED)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
    pkg_check_modules(OPENAL IMPORTED_TARGET openal)
    if(NOT OPENAL_FOUND)
      message(FATAL_ERROR "OpenAL Soft not found: install libopenal-dev (scripts/install-deps.sh does)")
    endif()
    target_link_libraries(skyscape_imgui PUBLIC glfw ${CMAKE_DL_LIBS})
    find_path(SKYSCAPE_STB_DIR stb_image_write.h PATH_SUFFIXES stb DOC "Folder holding stb_image_write.h")
    if(NOT SKYSCAPE_STB_DIR)
      message(FATAL_ERROR "stb_image_write.h not found: install libstb-dev or set -DSKYSCAPE_STB_DIR")
    endif()
    # libpng: the heightmap export's 16-bit greyscale PNGs (stb writes 8 bits only).
    find_package(PNG)
    if(NOT PNG_FOUND)
      message(FATAL_ERROR "libpng not found: install libpng-dev or set -DPNG_LIBRARY and -DPNG_PNG_INCLUDE_DIR")
    endif()
  endif()
endif()

if(SKYSCAPE_BUILD_TESTS)
  # GoogleTest: the installed package natively; built from source for WebAssembly.
  if(NOT EMSCRIPTEN)
    find_package(GTest QUIET)
  endif()
  if(NOT TARGET GTest::gtest_main)
    set(SKYSCAPE_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "GoogleTest source tree")
    if(NOT EXISTS "${SKYSCAPE_GTEST_SOURCE_DIR}/CMakeLists.txt")
      message(FATAL_ERROR "GoogleTest not found: install googletest or set -DSKYSCAPE_GTEST_SOURCE_DIR")
    endif()
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    set(gtest_disable_pthreads ON CACHE BOOL "" FORCE)
    add_subdirectory(${SKYSCAPE_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest_main)  # GoogleTest >= 1.11 defines it itself
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  endif()
endif()
