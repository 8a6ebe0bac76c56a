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

# navbox-test-stereo-sgm: the SGM matcher (companion/stereo/sgm) and the
# navbox-stereo command's files; the accuracy test on Middlebury cones with
# OpenCV's StereoSGBM beside it.
add_executable(navbox-test-stereo-sgm
  test_bad_input.cpp
  test_census.cpp
  test_filters.cpp
  test_middlebury_cones.cpp
  test_no_allocation.cpp
  test_pfm.cpp
  test_shifted_texture.cpp
  test_simd_agreement.cpp)
target_link_libraries(navbox-test-stereo-sgm PRIVATE navbox_stereo_io navbox_alloc_counter GTest::gtest_main)
target_compile_definitions(navbox-test-stereo-sgm PRIVATE NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
navbox_target_defaults(navbox-test-stereo-sgm)
gtest_discover_tests(navbox-test-stereo-sgm DISCOVERY_TIMEOUT 60)

# navbox-test-stereo-offload: the offload backend of the FPGA-host boundary
# against navbox-stereo-accel of this build (equality with the CPU backend,
# the double-buffered pipeline, an accelerator that dies, teardown).
add_executable(navbox-test-stereo-offload
  test_offload_accelerator_down.cpp
  test_offload_equality.cpp
  test_offload_pipeline.cpp)
target_link_libraries(navbox-test-stereo-offload PRIVATE navbox_stereo_offload navbox_stereo_io navbox_stereo_calibration
                                                         navbox_stereo_source navbox_alloc_counter GTest::gtest_main)
target_compile_definitions(navbox-test-stereo-offload PRIVATE
  NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  NAVBOX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  NAVBOX_SHARED_DATA_DIR="${NAVBOX_SHARED_DATA_DIR}"
  NAVBOX_STEREO_ACCEL_PATH="$<TARGET_FILE:navbox-stereo-accel>")
add_dependencies(navbox-test-stereo-offload navbox-stereo-accel)
navbox_target_defaults(navbox-test-stereo-offload)
gtest_discover_tests(navbox-test-stereo-offload DISCOVERY_TIMEOUT 60)

# navbox-test-stereo-rendered: the pipeline on the rendered world — the
# VI-Sensor pair rendered by sim/render in the shipped scenes, rectified and
# matched, against the renderer's depth in the rectified left geometry.
add_executable(navbox-test-stereo-rendered
  test_rectified_depth_view.cpp
  test_rendered_stereo.cpp)
target_link_libraries(navbox-test-stereo-rendered PRIVATE navbox_sim_render navbox_sim_world navbox_stereo_calibration
                                                          navbox_stereo_io GTest::gtest_main)
target_compile_definitions(navbox-test-stereo-rendered PRIVATE NAVBOX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                               NAVBOX_SHARED_DATA_DIR="${NAVBOX_SHARED_DATA_DIR}"
                                                               NAVBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/sim/scenes")
navbox_target_defaults(navbox-test-stereo-rendered)
gtest_discover_tests(navbox-test-stereo-rendered DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "${NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED}")

# navbox-test-stereo-daemon-loop: the stereo daemon's loop on scripted
# sources and a backend that fails on command, its allocations per frame
# with the DDS output, the EuRoC recording and a pair of (mock) cameras as
# its frame sources, and
# navbox-stereo run's start-up refusals.
add_executable(navbox-test-stereo-daemon-loop test_stereo_loop.cpp test_stereo_loop_no_allocation.cpp test_run_command.cpp
                                             test_euroc_frame_source.cpp test_camera_pair_frame_source.cpp)
target_link_libraries(navbox-test-stereo-daemon-loop PRIVATE navbox_stereo_run_command navbox_stereo_io navbox_mock_camera navbox_alloc_counter
                                                             opencv_imgcodecs GTest::gtest_main)
target_compile_definitions(navbox-test-stereo-daemon-loop PRIVATE NAVBOX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                                  NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                                  NAVBOX_SHARED_DATA_DIR="${NAVBOX_SHARED_DATA_DIR}"
                                                                  NAVBOX_STEREO_ACCEL_PATH="$<TARGET_FILE:navbox-stereo-accel>")
add_dependencies(navbox-test-stereo-daemon-loop navbox-stereo-accel)
navbox_target_defaults(navbox-test-stereo-daemon-loop)
gtest_discover_tests(navbox-test-stereo-daemon-loop DISCOVERY_TIMEOUT 60)
