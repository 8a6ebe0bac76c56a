add_executable(test_plot test_plot.cpp)
target_link_libraries(test_plot PRIVATE navbox_plot GTest::gtest_main)
navbox_target_defaults(test_plot)
gtest_discover_tests(test_plot DISCOVERY_TIMEOUT 30)
