# Writes OUTPUT: a C++ file holding each file in INPUTS as a string (without its comments and
# indentation), found by file name.
# Usage: cmake -DOUTPUT=out.cpp "-DINPUTS=a.vert|b.frag" -P EmbedShaders.cmake
string(REPLACE "|" ";" INPUTS "${INPUTS}")
set(body "")
foreach(path IN LISTS INPUTS)
  get_filename_component(name "${path}" NAME)
  file(READ "${path}" text)
  # What the drivers need, not the commentary (the files in shaders/ have it, and --shader-dir
  # reads them): line comments and indentation go, every line stays where it was, so a
  # compiler's line numbers are the file's. GLSL has no string literals for a "//" to hide in.
  string(REGEX REPLACE "//[^\n]*" "" text "${text}")
  string(REGEX REPLACE "\n[ \t]+" "\n" text "${text}")
  string(REGEX REPLACE "[ \t]+\n" "\n" text "${text}")
  string(REGEX REPLACE "^[ \t]+" "" text "${text}")
  string(APPEND body "    {\"${name}\", R\"skyglsl(${text})skyglsl\"},\n")
endforeach()
set(content "// Generated from shaders/ by cmake/EmbedShaders.cmake: do not edit.\n#include \"render/shader_program.h\"\n\nnamespace sky {\n\nconst EmbeddedShader kEmbeddedShaders[] = {\n${body}    {nullptr, nullptr},\n};\n\n}  // namespace sky\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
  if(old STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
