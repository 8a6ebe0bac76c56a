# Unit tests of the simulated world (navbox::sim, sim/world).
add_executable(test_world
  test_zoh_propagation.cpp
  test_thesis_flight.cpp
  test_landmark_flight.cpp
  test_imu_baro.cpp
  test_camera_trigger.cpp
  test_keyframe_vo_sensor.cpp
  test_prf_sensor.cpp
  test_vision_noise_factor.cpp
  test_no_allocation.cpp
  test_unit_normal.cpp)
target_link_libraries(test_world PRIVATE navbox_sim_world GTest::gtest GTest::gtest_main)
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(test_world)
endif()
include(GoogleTest)
gtest_discover_tests(test_world DISCOVERY_TIMEOUT 60)
