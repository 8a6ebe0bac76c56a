# The stereo daemon's calibration, rectification and dataset port. Fixture
# files in tests/data/stereo; the EuRoC tests read NAVBOX_SHARED_DATA_DIR
# and skip when it is absent.
function(navbox_stereo_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE navbox_stereo_calibration navbox_stereo_source navbox_alloc_counter
                                        opencv_calib3d opencv_features2d opencv_imgcodecs GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NAVBOX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                             NAVBOX_SHARED_DATA_DIR="${NAVBOX_SHARED_DATA_DIR}")
  navbox_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

navbox_stereo_test(navbox-test-stereo-calibration test_calibration_files.cpp test_stereo_rectifier.cpp)
navbox_stereo_test(navbox-test-stereo-euroc test_euroc_dataset.cpp test_euroc_epipolar.cpp)
