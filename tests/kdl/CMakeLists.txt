# Cross-checks of core's kinematics against KDL, loaded with kdl_parser. Tests only: core never
# depends on KDL. kdl_parser's CMake config and pkg-config file pull in ROS packages (pluginlib,
# ament) that are not installed, so its library and header are found by hand.
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
find_library(RINGTOSS_KDL_PARSER_LIBRARY kdl_parser)
find_path(RINGTOSS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
if(NOT RINGTOSS_KDL_PARSER_LIBRARY OR NOT RINGTOSS_KDL_PARSER_INCLUDE_DIR)
  message(FATAL_ERROR "kdl_parser not found (Debian package libkdl-parser-dev)")
endif()

add_executable(kdl_crosscheck_test kdl_crosscheck_test.cpp)
target_include_directories(kdl_crosscheck_test SYSTEM PRIVATE ${RINGTOSS_KDL_PARSER_INCLUDE_DIR})
target_link_libraries(kdl_crosscheck_test
  PRIVATE ringtoss_core ${RINGTOSS_KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL GTest::gtest_main)
target_compile_definitions(kdl_crosscheck_test PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(kdl_crosscheck_test DISCOVERY_TIMEOUT 60)

# Inverse dynamics and mass matrix against KDL's RNE solvers and ChainDynParam.
add_executable(inverse_dynamics_kdl_test inverse_dynamics_kdl_test.cpp)
target_include_directories(inverse_dynamics_kdl_test SYSTEM PRIVATE ${RINGTOSS_KDL_PARSER_INCLUDE_DIR})
target_link_libraries(inverse_dynamics_kdl_test
  PRIVATE ringtoss_core ${RINGTOSS_KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL GTest::gtest_main)
target_compile_definitions(inverse_dynamics_kdl_test PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(inverse_dynamics_kdl_test DISCOVERY_TIMEOUT 60)
