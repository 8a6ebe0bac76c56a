# navbox-wcet's own parts (rig, steps, statistics, A8 estimate, the report's
# checker) and a smoke run.
add_executable(navbox-test-wcet test_wcet.cpp wcet_report_check.cpp
  ${PROJECT_SOURCE_DIR}/tools/wcet/callgrind_probe.cpp ${PROJECT_SOURCE_DIR}/tools/wcet/wcet_report.cpp)
target_link_libraries(navbox-test-wcet PRIVATE navbox_rt_core navbox_sim_world navbox_alloc_counter
                                               nlohmann_json::nlohmann_json GTest::gtest_main)
if(NAVBOX_HAVE_CALLGRIND_H)
  target_compile_definitions(navbox-test-wcet PRIVATE NAVBOX_WCET_HAVE_CALLGRIND=1)
endif()
navbox_target_defaults(navbox-test-wcet)
gtest_discover_tests(navbox-test-wcet DISCOVERY_TIMEOUT 60)

# Reads a navbox-wcet JSON report and checks it (the smoke test's check).
add_executable(navbox-wcet-check-report check_wcet_report_main.cpp wcet_report_check.cpp)
target_include_directories(navbox-wcet-check-report PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox-wcet-check-report PRIVATE nlohmann_json::nlohmann_json)
navbox_target_defaults(navbox-wcet-check-report)

# Smoke run: every step is prepared, runs, does what it claims and allocates
# nothing (exit status), and the JSON names every step with its figures. No
# timing assertion. --llc-bytes keeps the cold runs' flush buffer small so the
# test stays well under a second; the real report flushes 2x the detected LLC.
add_test(NAME navbox-wcet-smoke
  COMMAND ${CMAKE_COMMAND}
    -DWCET=$<TARGET_FILE:navbox-wcet>
    -DCHECK=$<TARGET_FILE:navbox-wcet-check-report>
    -DJSON=${CMAKE_CURRENT_BINARY_DIR}/wcet-smoke.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_wcet_json.cmake)
set_tests_properties(navbox-wcet-smoke PROPERTIES TIMEOUT 120)
