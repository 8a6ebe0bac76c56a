# Unit tests of the LR-INS (rt_core/estimation): model Jacobians, strapdown and
# error model, UD vs dense equivalence, clone exactness, Monte Carlo
# consistency, rejections, keyframe bookkeeping and reference switching.
# Added by tests/CMakeLists.txt (add_subdirectory(unit/estimation)).
include(GoogleTest)

add_executable(test_estimation
  test_jacobians.cpp
  test_strapdown.cpp
  test_equivalence.cpp
  test_consistency.cpp
  test_rejections.cpp
  test_bookkeeping.cpp
  test_reference_switch.cpp
  test_output_predictor.cpp
  test_first_estimates.cpp)
target_link_libraries(test_estimation PRIVATE navbox_rt_core navbox_dense_lr_ins navbox_alloc_counter GTest::gtest_main)
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(test_estimation)
endif()
gtest_discover_tests(test_estimation DISCOVERY_TIMEOUT 60)
