# navbox-test-autopilot-can: the autopilot CAN protocol codec, the mock CAN
# segment, and AutopilotLink end to end against the simulated autopilot.
add_executable(navbox-test-autopilot-can
  test_autopilot_protocol.cpp
  test_mock_can_bus.cpp
  test_autopilot_link.cpp)
target_link_libraries(navbox-test-autopilot-can PRIVATE
  navbox_driver_autopilot_can navbox_mock_can navbox_sim_autopilot navbox_alloc_counter GTest::gtest_main
  Threads::Threads)
navbox_target_defaults(navbox-test-autopilot-can)
gtest_discover_tests(navbox-test-autopilot-can DISCOVERY_TIMEOUT 60)
