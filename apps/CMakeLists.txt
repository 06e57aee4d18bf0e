file(GLOB_RECURSE app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(dmsnav ${app_srcs})
target_link_libraries(dmsnav PRIVATE dmsnav::eval dmsnav::warnings)
