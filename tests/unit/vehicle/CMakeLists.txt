# Unit tests of the simulated vehicle (navbox::sim, sim/vehicle).
# --wrap=malloc/calloc/realloc: test_no_allocation.cpp counts every malloc of
# the statically linked code (Eigen's aligned_malloc included); the wrappers
# pass through.
add_executable(navbox-test-vehicle
  test_attitude_response.cpp
  test_dynamics.cpp
  test_estimate_error.cpp
  test_hover_ground.cpp
  test_invariant_determinism.cpp
  test_landing_gear.cpp
  test_motor_mixer.cpp
  test_no_allocation.cpp
  test_touchdown.cpp
  test_wind.cpp)
target_link_libraries(navbox-test-vehicle PRIVATE navbox_sim_vehicle navbox_alloc_counter
                                                  GTest::gtest GTest::gtest_main)
target_link_options(navbox-test-vehicle PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc
                    -Wl,--wrap=realloc)
navbox_target_defaults(navbox-test-vehicle)
gtest_discover_tests(navbox-test-vehicle DISCOVERY_TIMEOUT 60)
