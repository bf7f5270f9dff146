# Core unit tests: the same sources natively and as WebAssembly under Node (CTest runs the
# .js through CMAKE_CROSSCOMPILING_EMULATOR, set by the web preset).
include(GoogleTest)

include(${CMAKE_CURRENT_SOURCE_DIR}/benchmark.cmake)  # the reference generators and skyscape-bench

add_executable(skyscape_unit_tests
  unit/audio/test_flight_sound.cpp
  unit/config/test_settings.cpp
  unit/flight/test_aero.cpp
  unit/flight/test_aircraft_mesh.cpp
  unit/flight/test_chase_camera.cpp
  unit/flight/test_flight.cpp
  unit/flight/test_instruments.cpp
  unit/flight/test_landing.cpp
  unit/input/test_bindings.cpp
  unit/io/test_file_read.cpp
  unit/io/test_file_write.cpp
  unit/io/test_number_text.cpp
  unit/io/test_quote.cpp
  unit/input/test_input_script.cpp
  unit/math/test_camera.cpp
  unit/math/test_depth.cpp
  unit/math/test_jet.cpp
  unit/math/test_noise.cpp
  unit/math/test_portable.cpp
  unit/report/test_heap.cpp
  unit/report/test_startup_log.cpp
  unit/report/test_landing_records.cpp
  unit/report/test_stats.cpp
  unit/sim/test_replay.cpp
  unit/sim/test_simulation.cpp
  unit/sky/test_atmosphere.cpp
  unit/sky/test_night.cpp
  unit/sky/test_shadow_cascades.cpp
  unit/sky/test_sky.cpp
  unit/sky/test_sky_cubemap.cpp
  unit/terrain/test_airfields.cpp
  unit/terrain/test_continents.cpp
  unit/terrain/test_design_terrain.cpp
  unit/terrain/test_erosion.cpp
  unit/terrain/test_forest.cpp
  unit/terrain/test_heightmap.cpp
  unit/terrain/test_lod_selection.cpp
  unit/terrain/test_simd_paths.cpp
  unit/terrain/test_streaming_flight.cpp
  unit/terrain/test_terrain.cpp
  unit/terrain/test_tile_texels.cpp
  unit/terrain/test_tiles.cpp
  unit/terrain/test_tree_mesh.cpp
  unit/terrain/test_view_range.cpp
  unit/terrain/test_world_map.cpp
  unit/terrain/test_approach.cpp)
target_link_libraries(skyscape_unit_tests PRIVATE skyscape_core skyscape_reference GTest::gtest_main)
if(EMSCRIPTEN)
  target_link_options(skyscape_unit_tests PRIVATE -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
endif()
gtest_discover_tests(skyscape_unit_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)

