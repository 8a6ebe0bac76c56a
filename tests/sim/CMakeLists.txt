# The estimation scenarios of LR-INS in virtual time: a library used by
# navbox-sim and by the scenario tests. Reports are JSON (nlohmann-json), the
# command line CLI11.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(navbox_sim_scenarios STATIC
  flight_report.cpp
  flight_scenario.cpp
  landmark_report.cpp
  landmark_scenario.cpp
  landmark_variant_naive_double.cpp
  landmark_variant_naive_float.cpp
  landmark_variant_ud_double.cpp
  landmark_variant_ud_float.cpp)
target_include_directories(navbox_sim_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_scenarios PUBLIC navbox_rt_core navbox_sim_world navbox_plot navbox_alloc_counter
                                                  nlohmann_json::nlohmann_json)
navbox_target_defaults(navbox_sim_scenarios)

# The missions flown closed loop (navbox-sim fly).
add_library(navbox_sim_flight STATIC closed_loop_flight.cpp fly_metrics.cpp fly_report.cpp)
target_include_directories(navbox_sim_flight PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_flight PUBLIC navbox_sim_scenarios navbox_sim_missions
                                               navbox_mock_can navbox_driver_autopilot_can)
navbox_target_defaults(navbox_sim_flight)

add_executable(navbox-sim
  main.cpp
  command_flight.cpp
  command_fly.cpp
  command_landmark.cpp
  command_montecarlo.cpp)
target_link_libraries(navbox-sim PRIVATE navbox_sim_scenarios navbox_sim_flight CLI11::CLI11 Threads::Threads)
navbox_target_defaults(navbox-sim)

# Scenario tests: short versions of the thesis' figures, checked against their bounds.
add_executable(navbox-test-scenarios test_scenarios.cpp)
target_link_libraries(navbox-test-scenarios PRIVATE navbox_sim_scenarios GTest::gtest_main)
navbox_target_defaults(navbox-test-scenarios)
gtest_discover_tests(navbox-test-scenarios DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The closed-loop missions' figures.
add_executable(navbox-test-fly test_fly.cpp)
target_link_libraries(navbox-test-fly PRIVATE navbox_sim_flight GTest::gtest_main)
navbox_target_defaults(navbox-test-fly)
gtest_discover_tests(navbox-test-fly DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The CLI itself: --help works and bad input is refused with a clear message.
add_test(NAME navbox-sim.help COMMAND navbox-sim --help)
add_test(NAME navbox-sim.rejects-unknown-option COMMAND navbox-sim flight --bogus 1)
set_tests_properties(navbox-sim.rejects-unknown-option PROPERTIES WILL_FAIL TRUE)
add_test(NAME navbox-sim.rejects-bad-number COMMAND navbox-sim flight --f abc)
set_tests_properties(navbox-sim.rejects-bad-number PROPERTIES WILL_FAIL TRUE)
add_test(NAME navbox-sim.rejects-unknown-rotation COMMAND navbox-sim lr24h --hours 0.01 --rotation sideways)
set_tests_properties(navbox-sim.rejects-unknown-rotation PROPERTIES WILL_FAIL TRUE)
# A short landmark flight per switch rotation, with its JSON.
foreach(rotation yaw full identity)
  add_test(NAME navbox-sim.lr24h-rotation-${rotation}
           COMMAND navbox-sim lr24h --hours 0.02 --rotation ${rotation} --json lr24h-${rotation}.json)
endforeach()
