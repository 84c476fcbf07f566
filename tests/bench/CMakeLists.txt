# Benchmarks (Google Benchmark, Release builds): each tests/bench/*_bench.cpp is one executable.
find_package(benchmark REQUIRED)
file(GLOB RINGTOSS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source IN LISTS RINGTOSS_BENCHES)
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE ringtoss_core benchmark::benchmark)
  target_compile_definitions(${bench_name} PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# inverse_dynamics_bench also times KDL's solvers as a peer, when KDL and kdl_parser are there
# (found as in tests/kdl; kdl_parser by hand, its CMake config pulls in ROS packages).
if(TARGET inverse_dynamics_bench)
  pkg_check_modules(OROCOS_KDL IMPORTED_TARGET orocos-kdl)
  find_library(RINGTOSS_KDL_PARSER_LIBRARY kdl_parser)
  find_path(RINGTOSS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
  if(OROCOS_KDL_FOUND AND RINGTOSS_KDL_PARSER_LIBRARY AND RINGTOSS_KDL_PARSER_INCLUDE_DIR)
    target_include_directories(inverse_dynamics_bench SYSTEM PRIVATE ${RINGTOSS_KDL_PARSER_INCLUDE_DIR})
    target_link_libraries(inverse_dynamics_bench PRIVATE ${RINGTOSS_KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL)
    target_compile_definitions(inverse_dynamics_bench PRIVATE RINGTOSS_BENCH_WITH_KDL)
  endif()
endif()
