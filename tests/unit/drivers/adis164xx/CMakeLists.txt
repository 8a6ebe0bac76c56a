# The ADIS164xx driver against the simulated ADIS16407.
add_executable(navbox-test-adis164xx test_adis164xx.cpp)
target_link_libraries(navbox-test-adis164xx PRIVATE navbox_driver_adis164xx navbox_sim_adis16407
                      navbox_alloc_counter GTest::gtest_main)
navbox_target_defaults(navbox-test-adis164xx)
gtest_discover_tests(navbox-test-adis164xx DISCOVERY_TIMEOUT 60)
