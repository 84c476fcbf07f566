# Golden tests. Each case runs the shell in batch mode from its own folder, with no stdin, and
# compares stderr and the exit status byte for byte with the files beside it, and stdout byte for
# byte except the simulation results tolerances.txt names (golden_compare.h):
#   NAME.rts                   ->  ringtoss NAME.rts
#   bad_commands/NAME.rts      ->  ringtoss NAME.rts            (malformed commands)
#   bad_scenes/NAME.yaml       ->  ringtoss NAME.yaml -c quit   (malformed scene files)
# Expected output: NAME.stdout, NAME.stderr, NAME.status. A failing run must print exactly one
# line "FILE[:LINE]: error: MESSAGE" on stderr.
# Regenerate after an intended change:  cmake --build build --target update-golden
file(GLOB GOLDEN_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.rts
     ${CMAKE_CURRENT_SOURCE_DIR}/bad_commands/*.rts)
file(GLOB GOLDEN_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes/*.yaml)

# The comparer; its own tests are tests/unit/golden_compare_test.cpp.
add_executable(golden_compare golden_compare.cpp golden_compare_main.cpp)

set(RUN_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
set(update_commands "")
foreach(case_file IN LISTS GOLDEN_SCRIPTS GOLDEN_SCENES)
  file(RELATIVE_PATH case_name ${CMAKE_CURRENT_SOURCE_DIR} ${case_file})
  string(REGEX REPLACE "\\.(rts|yaml)$" "" test_name ${case_name})
  set(run_args -DRINGTOSS=$<TARGET_FILE:ringtoss> -DCASE=${case_file} -DCOMPARE=$<TARGET_FILE:golden_compare>
               -DTOLERANCES=${CMAKE_CURRENT_SOURCE_DIR}/tolerances.txt)
  add_test(NAME golden/${test_name} COMMAND ${CMAKE_COMMAND} ${run_args} -P ${RUN_GOLDEN})
  list(APPEND update_commands COMMAND ${CMAKE_COMMAND} ${run_args} -DUPDATE=ON -P ${RUN_GOLDEN})
endforeach()

add_custom_target(update-golden ${update_commands}
                  DEPENDS ringtoss golden_compare
                  COMMENT "Rewriting the expected output of every golden test"
                  VERBATIM)
