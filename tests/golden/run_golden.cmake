# Runs one golden case (see CMakeLists.txt). -DRINGTOSS=exe -DCASE=path [-DUPDATE=ON]
get_filename_component(case_dir ${CASE} DIRECTORY)
get_filename_component(case_file ${CASE} NAME)
string(REGEX REPLACE "\\.(rts|yaml)$" "" case_stem ${CASE})
if(CASE MATCHES "\\.yaml$")
  set(command ${RINGTOSS} ${case_file} -c quit)
else()
  set(command ${RINGTOSS} ${case_file})
endif()

execute_process(COMMAND ${command}
                WORKING_DIRECTORY ${case_dir}
                INPUT_FILE /dev/null
                OUTPUT_VARIABLE actual_stdout
                ERROR_VARIABLE actual_stderr
                RESULT_VARIABLE actual_status
                TIMEOUT 120)

if(UPDATE)
  file(WRITE ${case_stem}.stdout "${actual_stdout}")
  file(WRITE ${case_stem}.stderr "${actual_stderr}")
  file(WRITE ${case_stem}.status "${actual_status}\n")
  return()
endif()

set(failed FALSE)
if(NOT actual_status MATCHES "^[0-9]+$")
  message(SEND_ERROR "${case_file}: the shell did not exit normally: ${actual_status}")
  set(failed TRUE)
endif()
# Every failing run prints exactly one located error line.
if(NOT actual_status STREQUAL "0")
  if(NOT actual_stderr MATCHES "^[^\n:]+(:[0-9]+)?: error: [^\n]+\n$")
    message(SEND_ERROR "${case_file}: exit ${actual_status} without exactly one 'FILE:LINE: error: MESSAGE' line on stderr:\n${actual_stderr}")
    set(failed TRUE)
  endif()
endif()
foreach(stream stdout stderr status)
  set(expected_file ${case_stem}.${stream})
  if(NOT EXISTS ${expected_file})
    message(SEND_ERROR "${case_file}: missing ${expected_file} (run: cmake --build build --target update-golden)")
    set(failed TRUE)
    continue()
  endif()
  file(READ ${expected_file} expected)
  if(stream STREQUAL "status")
    set(actual "${actual_status}\n")
  else()
    set(actual "${actual_${stream}}")
  endif()
  if(NOT actual STREQUAL expected)
    string(MAKE_C_IDENTIFIER "${CASE}" case_id)
    set(actual_file ${CMAKE_CURRENT_BINARY_DIR}/actual-${case_id}.${stream})
    file(WRITE ${actual_file} "${actual}")
    execute_process(COMMAND diff -u ${expected_file} ${actual_file}
                    OUTPUT_VARIABLE difference)
    message(SEND_ERROR "${case_file}: ${stream} differs from ${expected_file}:\n${difference}")
    set(failed TRUE)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "golden test ${case_file} failed")
endif()
