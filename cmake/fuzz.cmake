# libFuzzer targets (docs/fuzzing.md). With DMSNAV_FUZZ on (clang only) every layer library gets
# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) on top of the ASan+UBSan of
# DMSNAV_SANITIZE, and each layer adds its targets from <layer>/fuzz/ with dmsnav_fuzz_target().
# The sanitize build (scripts/build.sh sanitize) is this build: its tests run on the same
# instrumented libraries, and tools/run_fuzzers.sh runs its fuzzers.

if(DMSNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DMSNAV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_custom_target(fuzzers)
endif()

# dmsnav_fuzz_target(<name> <source> [LIBS <targets...>] [INCLUDES <dirs...>])
# An executable <name> from one source with LLVMFuzzerTestOneInput, linked with libFuzzer's main.
function(dmsnav_fuzz_target name source)
  cmake_parse_arguments(F "" "" "LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${source})
  # core/fuzz/fuzz_support.hpp: the scratch folder and sandbox every target may use.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/fuzz ${F_INCLUDES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} dmsnav::warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Targets that need the project's data (a scenario's map) find it here.
  target_compile_definitions(${name} PRIVATE DMSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzzers ${name})
endfunction()

# Called once every layer is added: coverage instrumentation for the code under test. Tests and
# the command line link the same libraries; without libFuzzer the instrumentation's callbacks are
# the sanitizer runtime's no-ops.
function(dmsnav_fuzz_instrument_layers)
  if(NOT DMSNAV_FUZZ)
    return()
  endif()
  foreach(dir ${ARGN})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "STATIC_LIBRARY" AND t MATCHES "^dmsnav_")
        target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
      endif()
    endforeach()
  endforeach()
endfunction()
