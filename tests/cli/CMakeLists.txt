# Process-level checks of the executable (tests/cli/cli_checks.sh): a full stdout, stdin from
# /dev/zero, Ctrl-C during a run.
foreach(check stdout_full stdin_dev_zero interrupt_run)
  add_test(NAME cli/${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_checks.sh $<TARGET_FILE:ringtoss> ${PROJECT_SOURCE_DIR} ${check})
  set_tests_properties(cli/${check} PROPERTIES TIMEOUT 60)
  if(RINGTOSS_SANITIZE)
    set_tests_properties(cli/${check} PROPERTIES ENVIRONMENT RINGTOSS_SANITIZED=1)
  endif()
endforeach()

# Trials in 4 shards under GNU parallel, merged, and a killed shard resumed (shards_check.sh).
add_test(NAME cli/trial_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shards_check.sh $<TARGET_FILE:ringtoss> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/trial_shards PROPERTIES TIMEOUT 600)
