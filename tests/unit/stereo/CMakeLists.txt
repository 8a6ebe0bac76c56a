# navbox-test-stereo: the SGM matcher (companion/stereo/sgm) and the
# navbox-stereo command's files; the accuracy test on Middlebury cones with
# OpenCV's StereoSGBM beside it.
add_executable(navbox-test-stereo
  test_bad_input.cpp
  test_census.cpp
  test_filters.cpp
  test_middlebury_cones.cpp
  test_no_allocation.cpp
  test_pfm.cpp
  test_shifted_texture.cpp
  test_simd_agreement.cpp)
target_link_libraries(navbox-test-stereo PRIVATE navbox_stereo_io navbox_alloc_counter GTest::gtest_main)
target_compile_definitions(navbox-test-stereo PRIVATE NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
navbox_target_defaults(navbox-test-stereo)
gtest_discover_tests(navbox-test-stereo DISCOVERY_TIMEOUT 60)
