# The reference generators (the unit tests' and the benchmark's yardsticks) and the terrain
# benchmark (prints figures; ./skyscape.sh bench runs it natively and in Node). Included by
# tests/CMakeLists.txt, and by the threaded page's build (SKYSCAPE_WEB_THREADS), where only the
# benchmark's tile-builder throughput with worker threads is run (skyscape-bench --throughput).
set(SKYSCAPE_TESTS_DIR ${CMAKE_CURRENT_LIST_DIR})
add_library(skyscape_reference STATIC ${SKYSCAPE_TESTS_DIR}/support/reference_terrain.cpp
                                      ${SKYSCAPE_TESTS_DIR}/support/design_terrain.cpp)
target_include_directories(skyscape_reference PUBLIC ${SKYSCAPE_TESTS_DIR})
target_link_libraries(skyscape_reference PUBLIC skyscape_core)

add_executable(skyscape-bench ${SKYSCAPE_TESTS_DIR}/bench/bench_terrain.cpp)
target_link_libraries(skyscape-bench PRIVATE skyscape_core skyscape_reference)
if(EMSCRIPTEN)
  # Binaryen's link-time pass for size, as the page is linked (src/CMakeLists.txt).
  target_link_options(skyscape-bench PRIVATE $<$<CONFIG:Release>:-Os>)
endif()
if(EMSCRIPTEN AND SKYSCAPE_WEB_THREADS)
  # Worker threads as the threaded page has them: a pool of its workers' count, made at start.
  target_link_options(skyscape-bench PRIVATE -sENVIRONMENT=node,worker -sPTHREAD_POOL_SIZE=${SKYSCAPE_WEB_WORKERS}
                      -sINITIAL_MEMORY=268435456 -sEXIT_RUNTIME=1)
  target_compile_definitions(skyscape-bench PRIVATE SKYSCAPE_BENCH_MOST_WORKERS=${SKYSCAPE_WEB_WORKERS})
  set_target_properties(skyscape_reference skyscape-bench PROPERTIES EXCLUDE_FROM_ALL ON)
elseif(EMSCRIPTEN)
  target_link_options(skyscape-bench PRIVATE -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
endif()
