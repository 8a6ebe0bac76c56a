# The ADIS16470 driver against the simulated ADIS16470.
add_executable(navbox-test-adis16470 test_adis16470.cpp)
target_link_libraries(navbox-test-adis16470 PRIVATE navbox_driver_adis16470 navbox_sim_adis16470
                      navbox_mock_clock navbox_alloc_counter GTest::gtest_main)
navbox_target_defaults(navbox-test-adis16470)
gtest_discover_tests(navbox-test-adis16470 DISCOVERY_TIMEOUT 60)
