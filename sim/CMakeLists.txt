dmsnav_layer(NAME sim DEPS dmsnav::core)

# libFuzzer targets (cmake/fuzz.cmake, docs/fuzzing.md; tools/run_fuzzers.sh runs them).
if(DMSNAV_FUZZ)
  dmsnav_fuzz_target(sim_trajectory_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/trajectory_fuzz.cpp
                     LIBS dmsnav_sim)
endif()
