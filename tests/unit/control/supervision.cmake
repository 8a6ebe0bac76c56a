# navbox-test-flight-supervision: the low-level state machine (Paper 2 Table 1,
# Fig. 4), the fusion monitor and the emergency descent with its alpha-beta
# filter (Paper 2 §2.2) of rt_core/control. Included by
# tests/unit/control/CMakeLists.txt.
if(TARGET navbox_flight_supervision)
  add_executable(navbox-test-flight-supervision
    ${CMAKE_CURRENT_LIST_DIR}/test_state_machine.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_state_machine_refusals.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_fusion_monitor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_emergency_alpha_beta.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_emergency_descent.cpp)
  target_link_libraries(navbox-test-flight-supervision PRIVATE navbox_flight_supervision navbox_rt_core
                                                               navbox_alloc_counter GTest::gtest_main)
  navbox_target_defaults(navbox-test-flight-supervision)
  gtest_discover_tests(navbox-test-flight-supervision DISCOVERY_TIMEOUT 60)
endif()
