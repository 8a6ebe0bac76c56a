# navbox-test-control: the position controller (eq. 50) and the reference
# generator (Paper 3 §4.5, Fig. 10-11) of rt_core/control.
if(TARGET navbox_control)
  add_executable(navbox-test-control
    test_controller_closed_loop.cpp
    test_controller_force_to_attitude.cpp
    test_controller_inputs.cpp
    test_controller_no_alloc.cpp
    test_reference_generator.cpp
    test_reference_lowpass.cpp)
  target_link_libraries(navbox-test-control PRIVATE navbox_control navbox_rt_core
                                                    navbox_alloc_counter GTest::gtest_main)
  navbox_target_defaults(navbox-test-control)
  gtest_discover_tests(navbox-test-control DISCOVERY_TIMEOUT 60)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/supervision.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/flight_control.cmake)
