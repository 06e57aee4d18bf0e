# The dmsnav command line. Everything but main() lives in dmsnav_cli so tests can call it.
file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(dmsnav_cli STATIC ${cli_srcs})
target_include_directories(dmsnav_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dmsnav_cli PUBLIC dmsnav::eval PRIVATE dmsnav::warnings)
dmsnav_precompile(dmsnav_cli HEADERS <yaml-cpp/yaml.h> <nlohmann/json.hpp>)

add_executable(dmsnav src/main.cpp)
target_link_libraries(dmsnav PRIVATE dmsnav_cli dmsnav::warnings)

if(BUILD_TESTING AND DMSNAV_TOP_LEVEL)
  file(GLOB_RECURSE app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(apps_tests ${app_tests})
  target_link_libraries(apps_tests PRIVATE dmsnav_cli GTest::gtest_main dmsnav::warnings)
  target_compile_definitions(apps_tests PRIVATE DMSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                DMSNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/eval/test/data")
  gtest_discover_tests(apps_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The Must-show check on the real binary: two runs print the same JSON apart from wall_time.
  add_test(NAME cli.run_json_is_identical_across_runs
           COMMAND ${CMAKE_COMMAND} -DDMSNAV=$<TARGET_FILE:dmsnav>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/dynamic_world/peds_1.0.yaml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/test/run_twice.cmake)
endif()
