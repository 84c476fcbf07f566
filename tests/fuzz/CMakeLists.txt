# libFuzzer targets (clang only). Build and run, from the repository root:
#   CXX=clang++ cmake -S . -B build-fuzz -DRINGTOSS_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz -j2 --target fuzz_command_parser fuzz_scene_loader
#   build-fuzz/tests/fuzz/fuzz_scene_loader -max_total_time=600 tests/fuzz/corpus-scene tests/fuzz/seeds/scene
#   build-fuzz/tests/fuzz/fuzz_command_parser -max_total_time=600 tests/fuzz/corpus-command tests/fuzz/seeds/command
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RINGTOSS_FUZZ needs clang (CXX=clang++); fuzz targets skipped")
  return()
endif()
foreach(target fuzz_command_parser fuzz_scene_loader)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE ringtoss_shell ringtoss_core)
  target_compile_definitions(${target} PRIVATE RINGTOSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
