# navbox-rt as a whole: the process with the counting allocator, run against
# a real navbox-vo process over Cyclone DDS on loopback.
add_executable(navbox-rt-alloc-probe alloc_probe_main.cpp)
target_link_libraries(navbox-rt-alloc-probe PRIVATE navbox_rt_app navbox_alloc_counter)
navbox_target_defaults(navbox-rt-alloc-probe)

add_executable(navbox-test-rt test_navbox_rt.cpp)
target_link_libraries(navbox-test-rt PRIVATE navbox_hal GTest::gtest_main)  # navbox_hal: the include root
target_compile_definitions(navbox-test-rt PRIVATE
  NAVBOX_VO="$<TARGET_FILE:navbox-vo>"
  NAVBOX_RT_PROBE="$<TARGET_FILE:navbox-rt-alloc-probe>"
  NAVBOX_BOARDS="${PROJECT_SOURCE_DIR}/boards")
add_dependencies(navbox-test-rt navbox-vo navbox-rt-alloc-probe)
navbox_target_defaults(navbox-test-rt)
gtest_discover_tests(navbox-test-rt DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 90)

add_executable(navbox-test-rt-hostile test_navbox_rt_hostile.cpp)
target_link_libraries(navbox-test-rt-hostile PRIVATE navbox_link GTest::gtest_main)
target_compile_definitions(navbox-test-rt-hostile PRIVATE
  NAVBOX_VO="$<TARGET_FILE:navbox-vo>"
  NAVBOX_RT_PROBE="$<TARGET_FILE:navbox-rt-alloc-probe>"
  NAVBOX_BOARDS="${PROJECT_SOURCE_DIR}/boards")
add_dependencies(navbox-test-rt-hostile navbox-vo navbox-rt-alloc-probe)
navbox_target_defaults(navbox-test-rt-hostile)
gtest_discover_tests(navbox-test-rt-hostile DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_executable(navbox-test-filter-setup test_filter_setup.cpp)
target_link_libraries(navbox-test-filter-setup PRIVATE navbox_rt_app GTest::gtest_main)
navbox_target_defaults(navbox-test-filter-setup)
gtest_discover_tests(navbox-test-filter-setup DISCOVERY_TIMEOUT 60)

add_executable(navbox-test-imu-setup test_imu_setup.cpp)
target_link_libraries(navbox-test-imu-setup PRIVATE navbox_rt_app navbox_mock_clock GTest::gtest_main)
navbox_target_defaults(navbox-test-imu-setup)
gtest_discover_tests(navbox-test-imu-setup DISCOVERY_TIMEOUT 60)
