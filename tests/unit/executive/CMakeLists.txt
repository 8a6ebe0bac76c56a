# navbox-test-executive: the RT executive's primitives (rt_core/executive)
# and the testable parts of navbox-latency (tools/latency).
add_executable(navbox-test-executive test_concurrency.cpp test_statistics.cpp test_schedule.cpp)
target_link_libraries(navbox-test-executive PRIVATE navbox_rt_core navbox_hal navbox_alloc_counter
                                                    GTest::gtest_main Threads::Threads)
if(TARGET navbox_hal_linux)  # navbox_latency_core needs the Linux HAL
  target_sources(navbox-test-executive PRIVATE test_latency_tool.cpp)
  target_link_libraries(navbox-test-executive PRIVATE navbox_latency_core)
endif()
navbox_target_defaults(navbox-test-executive)
gtest_discover_tests(navbox-test-executive DISCOVERY_TIMEOUT 60)
