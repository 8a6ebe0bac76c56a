# navbox-rt as a whole: its simulation build navbox-rt-sim (which counts the
# RT threads' allocations) run against a real navbox-vo process over Cyclone
# DDS on loopback, and the real-board build checked for simulator code.

add_executable(navbox-test-rt test_navbox_rt.cpp)
target_link_libraries(navbox-test-rt PRIVATE navbox_hal nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(navbox-test-rt PRIVATE
  NAVBOX_VO="$<TARGET_FILE:navbox-vo>"
  NAVBOX_RT_SIM="$<TARGET_FILE:navbox-rt-sim>"
  NAVBOX_RT="$<TARGET_FILE:navbox-rt>"
  NAVBOX_BOARDS="${PROJECT_SOURCE_DIR}/boards")
add_dependencies(navbox-test-rt navbox-vo navbox-rt-sim navbox-rt)
navbox_target_defaults(navbox-test-rt)
gtest_discover_tests(navbox-test-rt DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 90)

add_executable(navbox-test-rt-hostile test_navbox_rt_hostile.cpp)
target_link_libraries(navbox-test-rt-hostile PRIVATE navbox_messages nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(navbox-test-rt-hostile PRIVATE
  NAVBOX_VO="$<TARGET_FILE:navbox-vo>"
  NAVBOX_RT_SIM="$<TARGET_FILE:navbox-rt-sim>"
  NAVBOX_RT="$<TARGET_FILE:navbox-rt>"
  NAVBOX_BOARDS="${PROJECT_SOURCE_DIR}/boards")
add_dependencies(navbox-test-rt-hostile navbox-vo navbox-rt-sim navbox-rt)
navbox_target_defaults(navbox-test-rt-hostile)
gtest_discover_tests(navbox-test-rt-hostile DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_executable(navbox-test-filter-setup test_filter_setup.cpp)
target_link_libraries(navbox-test-filter-setup PRIVATE navbox_rt_app navbox_sim_world GTest::gtest_main)
navbox_target_defaults(navbox-test-filter-setup)
gtest_discover_tests(navbox-test-filter-setup DISCOVERY_TIMEOUT 60)

add_executable(navbox-test-imu-setup test_imu_setup.cpp)
target_link_libraries(navbox-test-imu-setup PRIVATE navbox_rt_app navbox_mock_clock navbox_mock_spi
                      navbox_sim_adis16407 navbox_sim_adis16470 GTest::gtest_main)
navbox_target_defaults(navbox-test-imu-setup)
gtest_discover_tests(navbox-test-imu-setup DISCOVERY_TIMEOUT 60)
