# Benchmarks (Google Benchmark, Release builds): each tests/bench/*_bench.cpp is one executable.
find_package(benchmark REQUIRED)
file(GLOB RINGTOSS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source IN LISTS RINGTOSS_BENCHES)
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE ringtoss_core benchmark::benchmark)
  target_compile_definitions(${bench_name} PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
