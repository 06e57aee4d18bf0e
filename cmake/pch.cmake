# Precompiled headers (DMSNAV_PCH, docs/architecture.md "Build"). Each layer library and each
# layer's test executable precompiles the standard headers nearly every translation unit reaches
# through the project's headers, plus the heavy third-party ones its layer uses (yaml-cpp,
# nlohmann/json, Eigen; GoogleTest for tests). Only external headers: a project header in a PCH
# would rebuild the whole target on every edit of it. One PCH per target (not REUSE_FROM): the
# targets' definitions and flags differ (test data folders, libFuzzer coverage on the libraries
# only), and clang refuses a PCH built with other definitions.
option(DMSNAV_PCH "Precompile the standard and third-party headers of the layers and their tests" ON)

set(DMSNAV_PCH_STD
    <algorithm> <array> <cmath> <cstddef> <cstdint> <filesystem> <functional> <limits> <map>
    <memory> <optional> <set> <sstream> <stdexcept> <string> <string_view> <unordered_map>
    <utility> <variant> <vector>)
set(DMSNAV_PCH_TEST <fstream> <gtest/gtest.h>)

# dmsnav_precompile(<target> [TEST] [HEADERS <headers...>])
function(dmsnav_precompile target)
  if(NOT DMSNAV_PCH)
    return()
  endif()
  cmake_parse_arguments(P "TEST" "" "HEADERS" ${ARGN})
  set(headers ${DMSNAV_PCH_STD} ${P_HEADERS})
  if(P_TEST)
    list(APPEND headers ${DMSNAV_PCH_TEST})
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
  # GCC 12 does not keep a header's #pragma GCC diagnostic in its PCH, and libstdc++'s
  # bits/char_traits.h silences these three around char_traits: with the PCH, std::string's
  # operator+ inlined at -O3 reports -Wstringop-overflow false positives (the kind -Wno-restrict
  # is for, cmake/warnings.cmake) that the same headers included as text do not.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread
                                             -Wno-array-bounds)
  endif()
endfunction()
