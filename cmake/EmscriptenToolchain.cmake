# Finds Emscripten's own toolchain file wherever Emscripten is installed (emsdk, Debian's
# package, Homebrew): `em-config EMSCRIPTEN_ROOT` names the root, or set EMSCRIPTEN_ROOT.
if(NOT DEFINED ENV{EMSCRIPTEN_ROOT})
  find_program(SKYSCAPE_EM_CONFIG em-config)
  if(NOT SKYSCAPE_EM_CONFIG)
    message(FATAL_ERROR "Emscripten not found: install it (emsdk or the emscripten package) so em-config is on PATH, or set EMSCRIPTEN_ROOT")
  endif()
  execute_process(COMMAND ${SKYSCAPE_EM_CONFIG} EMSCRIPTEN_ROOT OUTPUT_VARIABLE _sky_em_root OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _sky_em_result)
  if(NOT _sky_em_result EQUAL 0 OR NOT EXISTS "${_sky_em_root}")
    message(FATAL_ERROR "em-config EMSCRIPTEN_ROOT failed; set EMSCRIPTEN_ROOT to Emscripten's folder")
  endif()
else()
  set(_sky_em_root "$ENV{EMSCRIPTEN_ROOT}")
endif()
include("${_sky_em_root}/cmake/Modules/Platform/Emscripten.cmake")
