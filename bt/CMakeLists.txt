dmsnav_layer(NAME bt DEPS dmsnav::core PRIVATE_DEPS tinyxml2::tinyxml2)

# libFuzzer targets (cmake/fuzz.cmake, docs/fuzzing.md; tools/run_fuzzers.sh runs them).
if(DMSNAV_FUZZ)
  foreach(name xml_loader script btlog)
    dmsnav_fuzz_target(bt_${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_fuzz.cpp
                       LIBS dmsnav_bt tinyxml2::tinyxml2 INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endforeach()
endif()
