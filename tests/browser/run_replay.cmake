# One browser test: plan (and execute) SCENE, export the replay to OUT.html, check it in Chromium
# (replay_check.js), leaving the release screenshot at OUT_release.png.
# -DRINGTOSS=exe -DNODE=node -DCHROMIUM=chromium -DCHECK=replay_check.js -DSCENE=scene.yaml -DMODE=execute|plan -DOUT=prefix
set(commands -c plan)
if(MODE STREQUAL "execute")
  list(APPEND commands -c execute)
endif()
list(APPEND commands -c "export replay ${OUT}.html")
execute_process(COMMAND ${RINGTOSS} ${SCENE} ${commands}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status TIMEOUT 120)
string(REGEX MATCH "exported the replay[^\n]*" exported "${out}")
message(STATUS "${exported}")
if(NOT status STREQUAL "0")
  message(FATAL_ERROR "ringtoss failed (${status}):\n${err}")
endif()
execute_process(COMMAND ${NODE} ${CHECK} --chromium ${CHROMIUM} --page ${OUT}.html --screenshot ${OUT}_release.png
                        --min-fps 30 --max-mb 5
                RESULT_VARIABLE status TIMEOUT 150)
if(NOT status STREQUAL "0")
  message(FATAL_ERROR "the replay page failed its checks in Chromium (${status})")
endif()
