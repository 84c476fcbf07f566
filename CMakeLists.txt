cmake_minimum_required(VERSION 3.25)
project(ringtoss VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RINGTOSS_WERROR "Treat compiler warnings as errors" OFF)
option(RINGTOSS_BUILD_TESTS "Build unit, golden and KDL tests" ON)
option(RINGTOSS_BUILD_BENCH "Build Google Benchmark targets" ON)
option(RINGTOSS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(RINGTOSS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(RINGTOSS_WERROR)
  add_compile_options(-Werror)
endif()
if(RINGTOSS_FUZZ)
  # Coverage instrumentation and sanitizers for every library the fuzz targets reach.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RINGTOSS_SANITIZE)
  # Every UB report is an error (a test that only prints one would pass).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package; scripts/setup.sh installs them.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EIGEN3 REQUIRED IMPORTED_TARGET eigen3)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
# OMPL (transit moves around obstacles): its pkg-config file is broken on Debian 12, its CMake file works.
find_package(ompl REQUIRED)

add_subdirectory(core)
add_subdirectory(shell)

if(RINGTOSS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
