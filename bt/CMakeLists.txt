dmsnav_layer(NAME bt DEPS dmsnav::core PRIVATE_DEPS tinyxml2::tinyxml2)

# libFuzzer targets (tools/run_fuzzers.sh builds and runs them in build/fuzz with clang).
if(DMSNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DMSNAV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                 -fno-omit-frame-pointer)
  # The code under test gets coverage and sanitizer instrumentation too.
  foreach(lib dmsnav_bt dmsnav_core)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                          -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  endforeach()
  foreach(name xml_loader script)
    add_executable(bt_${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}_fuzz.cpp)
    target_include_directories(bt_${name}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(bt_${name}_fuzz PRIVATE dmsnav_bt tinyxml2::tinyxml2 dmsnav::warnings)
    target_compile_options(bt_${name}_fuzz PRIVATE ${fuzz_flags})
    target_link_options(bt_${name}_fuzz PRIVATE ${fuzz_flags})
  endforeach()
endif()
