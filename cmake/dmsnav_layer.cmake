# dmsnav_layer(NAME <layer> DEPS <targets...> [PRIVATE_DEPS <targets...>] [TEST_DEPS <targets...>]
#              [PCH <headers...>])
# One static library per layer (STYLE 1, 10): sources are src/*.cpp, public headers in include/,
# tests in test/*_test.cpp (one executable per layer, every case discovered by ctest).
# PCH: third-party headers the layer's library and tests precompile besides the standard ones
# (cmake/pch.cmake); only headers of the layer's dependencies, never the project's.
function(dmsnav_layer)
  cmake_parse_arguments(L "" "NAME" "DEPS;PRIVATE_DEPS;TEST_DEPS;PCH" ${ARGN})
  set(target dmsnav_${L_NAME})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT srcs)
    # A layer that has no sources yet is an interface target, so the layers above link it.
    add_library(${target} INTERFACE)
    add_library(dmsnav::${L_NAME} ALIAS ${target})
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${L_DEPS})
    return()
  endif()
  add_library(${target} STATIC ${srcs})
  add_library(dmsnav::${L_NAME} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${L_DEPS} PRIVATE dmsnav::warnings ${L_PRIVATE_DEPS})
  dmsnav_precompile(${target} HEADERS ${L_PCH})
  if(BUILD_TESTING AND DMSNAV_TOP_LEVEL)
    file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
    file(GLOB_RECURSE test_support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/support/*.cpp)
    if(tests)
      add_executable(${L_NAME}_tests ${tests} ${test_support})
      target_include_directories(${L_NAME}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test
                                                         ${CMAKE_CURRENT_SOURCE_DIR}/src)
      target_link_libraries(${L_NAME}_tests PRIVATE ${target} ${L_TEST_DEPS} GTest::gtest_main
                                                    GTest::gmock dmsnav::warnings)
      dmsnav_precompile(${L_NAME}_tests TEST HEADERS ${L_PCH})
      # Tests find the project's data and ../shared through these.
      target_compile_definitions(${L_NAME}_tests PRIVATE
        DMSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        DMSNAV_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
        DMSNAV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
      gtest_discover_tests(${L_NAME}_tests DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
  endif()
endfunction()
