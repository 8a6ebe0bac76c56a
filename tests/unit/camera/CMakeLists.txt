# The mock camera port with a test source.
add_executable(navbox-test-mock-camera test_mock_camera.cpp)
target_link_libraries(navbox-test-mock-camera PRIVATE navbox_mock_camera navbox_alloc_counter GTest::gtest_main)
navbox_target_defaults(navbox-test-mock-camera)
gtest_discover_tests(navbox-test-mock-camera DISCOVERY_TIMEOUT 60)
