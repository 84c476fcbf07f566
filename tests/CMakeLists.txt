find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests for core: every tests/unit/*_test.cpp. RINGTOSS_SOURCE_DIR lets tests find scenes/.
file(GLOB RINGTOSS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
# The golden comparer's logic is tested there too.
add_executable(ringtoss_unit_tests ${RINGTOSS_UNIT_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_compare.cpp)
# librsvg rasterises the SVG plots in plot_test.cpp: an independent renderer, for the tests only.
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
target_link_libraries(ringtoss_unit_tests PRIVATE ringtoss_core ringtoss_shell GTest::gtest_main PkgConfig::RSVG)
target_compile_definitions(ringtoss_unit_tests PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ringtoss_unit_tests DISCOVERY_TIMEOUT 60)

# Cross-checks against KDL (a second kinematics library).
add_subdirectory(kdl)

# Cross-checks against MuJoCo (the air model).
add_subdirectory(mujoco)

# Process-level checks of the executable.
add_subdirectory(cli)

# Golden tests: tests/golden/NAME.rts with NAME.stdout, NAME.stderr, NAME.status beside it.
add_subdirectory(golden)

# The replay page in headless Chromium (needs chromium, node, libjs-three).
option(RINGTOSS_BROWSER_TESTS "Test the replay page in headless Chromium" ON)
if(RINGTOSS_BROWSER_TESTS)
  add_subdirectory(browser)
endif()

if(RINGTOSS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(RINGTOSS_FUZZ)
  add_subdirectory(fuzz)
endif()
