# Runs one bad-input case through the real flowcenterline binary and checks
# that it fails the way a user can act on:
#   - exit status 2 (bad input) or 3 (a stage failed): not 0, not a signal;
#   - standard error names the input (NAMES) and the problem (EXPECT regex),
#     in the tool's words only: no log line of VTK's;
#   - nothing is written: OUTPUT (folder or file) does not exist afterwards,
#     and no temporary sibling is left beside it.
#
# cmake -DTOOL=... -DOUTPUT=... -DNAMES=... -DEXPECT=... -DARGS=a|b|c [-DCREATE_PARENT=OFF] -P RunBadInputCase.cmake
# CREATE_PARENT=OFF: OUTPUT's folder is left missing (and must stay so).
foreach(variable TOOL OUTPUT NAMES EXPECT ARGS)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "RunBadInputCase: ${variable} is not set")
  endif()
endforeach()

string(REPLACE "|" ";" arguments "${ARGS}")
file(REMOVE_RECURSE "${OUTPUT}")
get_filename_component(parent "${OUTPUT}" DIRECTORY)
get_filename_component(outputName "${OUTPUT}" NAME)
if(NOT DEFINED CREATE_PARENT OR CREATE_PARENT)
  file(MAKE_DIRECTORY "${parent}")
else()
  file(REMOVE_RECURSE "${parent}")
endif()

execute_process(COMMAND "${TOOL}" ${arguments}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
message(STATUS "command: ${TOOL} ${arguments}")
message(STATUS "exit status: ${status}")
message(STATUS "stderr:\n${err}")

set(failures "")
if(NOT status MATCHES "^[23]$")
  string(APPEND failures "exit status is '${status}', expected 2 (bad input) or 3 (stage failure)\n")
endif()
string(FIND "${err}" "${NAMES}" namePosition)
if(namePosition EQUAL -1)
  string(APPEND failures "standard error does not name '${NAMES}'\n")
endif()
if(NOT err MATCHES "${EXPECT}")
  string(APPEND failures "standard error does not say what is wrong (expected to match '${EXPECT}')\n")
endif()
if(err MATCHES "ERR\\||vtk[A-Za-z]+\\.cxx:[0-9]+")
  string(APPEND failures "standard error holds VTK's own log lines, not only the tool's message\n")
endif()
if(NOT err MATCHES "flowcenterline: ")
  string(APPEND failures "no 'flowcenterline: ' error line on standard error\n")
endif()
if(EXISTS "${OUTPUT}")
  string(APPEND failures "the output '${OUTPUT}' was created by a failed run\n")
endif()
if(DEFINED CREATE_PARENT AND NOT CREATE_PARENT AND EXISTS "${parent}")
  string(APPEND failures "the missing output folder '${parent}' was created by a failed run\n")
endif()
file(GLOB leftovers "${parent}/.${outputName}.tmp*")
if(leftovers)
  string(APPEND failures "temporary files left behind: ${leftovers}\n")
endif()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
