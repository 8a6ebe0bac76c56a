# Scenario tests: short versions of the README's estimation figures, checked against their bounds.
add_executable(navbox-test-scenarios test_scenarios.cpp)
target_link_libraries(navbox-test-scenarios PRIVATE navbox_sim_scenarios GTest::gtest_main)
navbox_target_defaults(navbox-test-scenarios)
gtest_discover_tests(navbox-test-scenarios DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The missions' figures, flown closed loop.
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
