dmsnav_layer(NAME core DEPS yaml-cpp PRIVATE_DEPS CLI11::CLI11)
set_source_files_properties(src/command_line.cpp PROPERTIES
                            COMPILE_DEFINITIONS DMSNAV_VERSION="${PROJECT_VERSION}")
if(PNG_FOUND)
  target_link_libraries(dmsnav_core PRIVATE PNG::PNG)
  target_compile_definitions(dmsnav_core PRIVATE DMSNAV_HAVE_PNG=1)
endif()

# libFuzzer targets (cmake/fuzz.cmake, docs/fuzzing.md; tools/run_fuzzers.sh runs them).
if(DMSNAV_FUZZ)
  dmsnav_fuzz_target(core_map_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/map_fuzz.cpp LIBS dmsnav_core)
endif()
