# navbox-test-flight-control: FlightControl (rt_core/control/flight_control.hpp),
# the control thread's flight logic as one object (Paper 3 §4.5, Paper 2 §2.2),
# in closed loop on a point mass. Included by tests/unit/control/CMakeLists.txt.
if(TARGET navbox_flight_control)
  add_executable(navbox-test-flight-control ${CMAKE_CURRENT_LIST_DIR}/test_flight_control_flow.cpp
                                            ${CMAKE_CURRENT_LIST_DIR}/test_flight_control_emergency.cpp
                                            ${CMAKE_CURRENT_LIST_DIR}/test_flight_control_loop.cpp)
  target_link_libraries(navbox-test-flight-control PRIVATE navbox_flight_control navbox_rt_core
                                                           navbox_alloc_counter GTest::gtest_main)
  navbox_target_defaults(navbox-test-flight-control)
  gtest_discover_tests(navbox-test-flight-control DISCOVERY_TIMEOUT 60)
endif()
