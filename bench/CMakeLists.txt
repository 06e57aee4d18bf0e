# Google Benchmark programs: one executable per *_bench.cpp, never run by ctest (STYLE 9).
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dmsnav::eval benchmark::benchmark dmsnav::warnings)
  target_compile_definitions(${name} PRIVATE DMSNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
