# Cross-checks of core's kinematics against KDL, loaded with kdl_parser. Tests only: core never
# depends on KDL. kdl_parser's CMake config and pkg-config file pull in ROS packages (pluginlib,
# ament) that are not installed, so its library and header are found by hand.
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
find_library(RINGTOSS_KDL_PARSER_LIBRARY kdl_parser)
find_path(RINGTOSS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
if(NOT RINGTOSS_KDL_PARSER_LIBRARY OR NOT RINGTOSS_KDL_PARSER_INCLUDE_DIR)
  message(FATAL_ERROR "kdl_parser not found (Debian package libkdl-parser-dev)")
endif()

# One GoogleTest executable per cross-check, linked against core, KDL and kdl_parser.
function(ringtoss_kdl_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} SYSTEM PRIVATE ${RINGTOSS_KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(${name}
    PRIVATE ringtoss_core ${RINGTOSS_KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Forward kinematics and Jacobians against KDL at random configurations.
ringtoss_kdl_test(kdl_crosscheck_test)
# Inverse dynamics and mass matrix against KDL's RNE solvers and ChainDynParam.
ringtoss_kdl_test(inverse_dynamics_kdl_test)
