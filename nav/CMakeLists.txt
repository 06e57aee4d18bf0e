dmsnav_layer(NAME nav DEPS dmsnav::core dmsnav::bt PCH <yaml-cpp/yaml.h>)

# libFuzzer targets (cmake/fuzz.cmake, docs/fuzzing.md; tools/run_fuzzers.sh runs them).
if(DMSNAV_FUZZ)
  dmsnav_fuzz_target(nav_params_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/nav_params_fuzz.cpp
                     LIBS dmsnav_nav)
endif()
