# Browser tests: the replay page (export replay) opened in headless Chromium by a plain Node
# script over the DevTools pipe (replay_check.js): no JavaScript error, no network, the ready flag,
# the thrown object's pixels at the release, the frame rate (>= 30 fps), the file size (<= 5 MB).
# scripts/setup.sh installs chromium, nodejs and libjs-three.
find_program(RINGTOSS_CHROMIUM NAMES chromium chromium-browser)
find_program(RINGTOSS_NODE NAMES node nodejs)
if(NOT RINGTOSS_CHROMIUM OR NOT RINGTOSS_NODE OR NOT EXISTS "${RINGTOSS_THREE_JS}")
  message(FATAL_ERROR "the browser tests need chromium, node and ${RINGTOSS_THREE_JS} (libjs-three): "
                      "run scripts/setup.sh, or configure with -DRINGTOSS_BROWSER_TESTS=OFF")
endif()

set(RUN_REPLAY ${CMAKE_CURRENT_SOURCE_DIR}/run_replay.cmake)
foreach(case IN ITEMS "toss;ring_toss.yaml;execute" "inverted;inverted_toss.yaml;execute" "plan_only;ring_toss.yaml;plan")
  list(GET case 0 name)
  list(GET case 1 scene)
  list(GET case 2 mode)
  add_test(NAME browser/replay_${name}
           COMMAND ${CMAKE_COMMAND} -DRINGTOSS=$<TARGET_FILE:ringtoss> -DNODE=${RINGTOSS_NODE}
                   -DCHROMIUM=${RINGTOSS_CHROMIUM} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/replay_check.js
                   -DSCENE=${PROJECT_SOURCE_DIR}/scenes/${scene} -DMODE=${mode}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_${name} -P ${RUN_REPLAY})
  # Software WebGL needs the cores to itself to show its frame rate.
  set_tests_properties(browser/replay_${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
endforeach()
