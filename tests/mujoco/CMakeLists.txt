# Cross-checks against MuJoCo (Debian's libmujoco-dev, a test-only dependency as in tests/bench):
# the air model's free flight against MuJoCo's ellipsoid fluid model. Without MuJoCo the test
# builds and skips itself.
find_library(RINGTOSS_MUJOCO_LIBRARY mujoco)
find_path(RINGTOSS_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
add_executable(air_mujoco_test air_mujoco_test.cpp)
target_link_libraries(air_mujoco_test PRIVATE ringtoss_core GTest::gtest_main)
if(RINGTOSS_MUJOCO_LIBRARY AND RINGTOSS_MUJOCO_INCLUDE_DIR)
  target_include_directories(air_mujoco_test SYSTEM PRIVATE ${RINGTOSS_MUJOCO_INCLUDE_DIR})
  target_link_libraries(air_mujoco_test PRIVATE ${RINGTOSS_MUJOCO_LIBRARY})
  target_compile_definitions(air_mujoco_test PRIVATE RINGTOSS_WITH_MUJOCO)
else()
  message(STATUS "MuJoCo not found: air_mujoco_test skips")
endif()
gtest_discover_tests(air_mujoco_test DISCOVERY_TIMEOUT 60)
