# ctest smoke test of navbox-wcet: runs it with --runs 20 and checks that its
# JSON report holds every step with max_us, p99_us and instructions, and the
# worst cycle against the period. Usage:
#   cmake -DWCET=<navbox-wcet> -DJSON=<out.json> -P check_wcet_json.cmake
if(NOT WCET OR NOT JSON)
  message(FATAL_ERROR "give -DWCET=<path to navbox-wcet> -DJSON=<output file>")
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
file(READ ${JSON} doc)
string(JSON period GET "${doc}" period_us)
if(NOT period EQUAL 1000)
  message(FATAL_ERROR "period_us is '${period}', expected 1000")
endif()
string(JSON worst GET "${doc}" worst_cycle_us)
if(NOT worst GREATER 0)
  message(FATAL_ERROR "worst_cycle_us is '${worst}'")
endif()
foreach(step strapdown prediction_full clone_in_prediction marginalize delta_pose_update
             prf_augmentation reference_switch reference_switch_pose worst_cycle
             worst_cycle_augmentation worst_cycle_prf_switch)
  string(JSON max ERROR_VARIABLE e1 GET "${doc}" steps ${step} max_us)
  string(JSON p99 ERROR_VARIABLE e2 GET "${doc}" steps ${step} p99_us)
  string(JSON itype ERROR_VARIABLE e3 TYPE "${doc}" steps ${step} instructions)
  if(e1 OR e2 OR e3)
    message(FATAL_ERROR "step '${step}' incomplete in ${JSON}: ${e1} ${e2} ${e3}")
  endif()
  if(NOT max GREATER 0 OR p99 GREATER max)
    message(FATAL_ERROR "step '${step}': max_us ${max}, p99_us ${p99}")
  endif()
  if(NOT (itype STREQUAL "NUMBER" OR itype STREQUAL "NULL"))
    message(FATAL_ERROR "step '${step}': instructions is a ${itype}")
  endif()
endforeach()
message(STATUS "navbox-wcet JSON complete; worst cycle ${worst} us")
