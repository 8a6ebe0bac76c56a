# navbox-wcet: worst-case execution time report of the LR-INS RT steps at full
# capacity. Meaningful numbers need a Release build:
#   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release && cmake --build build/release --target navbox-wcet
#   build/release/tests/wcet/navbox-wcet --json wcet.json --markdown wcet.md
# Added by tests/CMakeLists.txt once this file exists.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h NAVBOX_HAVE_CALLGRIND_H)

add_executable(navbox-wcet
  main.cpp
  wcet_options.cpp
  measurement_env.cpp
  callgrind_probe.cpp
  wcet_report.cpp)
target_link_libraries(navbox-wcet PRIVATE navbox_rt_core navbox_sim_world navbox_alloc_counter CLI11::CLI11
                                          nlohmann_json::nlohmann_json)
target_compile_definitions(navbox-wcet PRIVATE NAVBOX_WCET_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(NAVBOX_HAVE_CALLGRIND_H)
  target_compile_definitions(navbox-wcet PRIVATE NAVBOX_WCET_HAVE_CALLGRIND=1)
endif()
navbox_target_defaults(navbox-wcet)

# Unit tests of the tool's own parts (rig, steps, statistics, A8 estimate).
add_executable(navbox-test-wcet test_wcet.cpp callgrind_probe.cpp wcet_report.cpp wcet_report_check.cpp)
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
