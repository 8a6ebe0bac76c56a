# ctest smoke test of navbox-wcet: runs it with --runs 20 and checks its JSON
# report with navbox-wcet-check-report (every step with max_us, p99_us and
# instructions, and the worst cycle against the period). Usage:
#   cmake -DWCET=<navbox-wcet> -DCHECK=<navbox-wcet-check-report> -DJSON=<out.json> -P check_wcet_json.cmake
if(NOT WCET OR NOT CHECK OR NOT JSON)
  message(FATAL_ERROR "give -DWCET=<path to navbox-wcet> -DCHECK=<path to navbox-wcet-check-report> "
                      "-DJSON=<output file>")
endif()
file(REMOVE ${JSON})
execute_process(
  COMMAND ${WCET} --runs 20 --llc-bytes 1048576 --json ${JSON}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "navbox-wcet failed (${rc}):\n${err}\n${out}")
endif()
execute_process(
  COMMAND ${CHECK} ${JSON}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${err}${out}")
endif()
message(STATUS "${out}")
