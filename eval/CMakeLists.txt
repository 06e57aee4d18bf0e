dmsnav_layer(NAME eval DEPS dmsnav::core dmsnav::bt dmsnav::sim dmsnav::nav dmsnav::dynamic dmsnav::predictive dmsnav::supervisor nlohmann_json::nlohmann_json
             PCH <yaml-cpp/yaml.h> <nlohmann/json.hpp>)
target_compile_definitions(dmsnav_eval PRIVATE DMSNAV_EVAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libFuzzer targets (cmake/fuzz.cmake, docs/fuzzing.md; tools/run_fuzzers.sh runs them).
if(DMSNAV_FUZZ)
  foreach(name scenario suite)
    dmsnav_fuzz_target(eval_${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_fuzz.cpp
                       LIBS dmsnav_eval)
  endforeach()
endif()
