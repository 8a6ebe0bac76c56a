# Multi-process integration tests over DDS (loopback only, one domain id and
# discovery tag per test process). navbox-test-dds-link: conversions and
# validation, the link in one process against a raw (hostile) writer, the
# pieces of navbox-vo, and the link against a real navbox-vo child.
add_executable(navbox-test-dds-link
  test_msg_conversions.cpp
  test_dds_link.cpp
  test_vo_pieces.cpp
  test_vo_process.cpp)
target_link_libraries(navbox-test-dds-link PRIVATE
  navbox_link navbox_vo_sim navbox_sim_world navbox_alloc_counter GTest::gtest_main)
target_compile_definitions(navbox-test-dds-link PRIVATE
  NAVBOX_VO_EXE="$<TARGET_FILE:navbox-vo>"
  NAVBOX_LINK_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/messages/cyclonedds-loopback.xml")
add_dependencies(navbox-test-dds-link navbox-vo)
navbox_target_defaults(navbox-test-dds-link)
gtest_discover_tests(navbox-test-dds-link DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 30)

# navbox-test-stereo-daemon: a real navbox-stereo run child over DDS (the
# EuRoC excerpt of NAVBOX_SHARED_DATA_DIR; skips when it is absent).
add_executable(navbox-test-stereo-daemon test_stereo_daemon_process.cpp)
target_link_libraries(navbox-test-stereo-daemon PRIVATE navbox_messages nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(navbox-test-stereo-daemon PRIVATE
  NAVBOX_STEREO_EXE="$<TARGET_FILE:navbox-stereo>"
  NAVBOX_SHARED_DATA_DIR="${NAVBOX_SHARED_DATA_DIR}")
add_dependencies(navbox-test-stereo-daemon navbox-stereo)
navbox_target_defaults(navbox-test-stereo-daemon)
gtest_discover_tests(navbox-test-stereo-daemon DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
