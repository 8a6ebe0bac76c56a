# The rendered cameras and the scenes (sim/render, sim/scenes), in
# NAVBOX_RENDER_TEST_ENVIRONMENT (tests/CMakeLists.txt).
add_executable(navbox-test-render
  test_render_geometry.cpp
  test_sensor_noise.cpp
  test_scene_loading.cpp
  test_camera_rig_file.cpp
  test_shipped_scenes.cpp)
target_link_libraries(navbox-test-render PRIVATE navbox_sim_render navbox_sim_world navbox_sim_missions
  navbox_alloc_counter GTest::gtest_main)
target_compile_definitions(navbox-test-render PRIVATE NAVBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/sim/scenes"
  NAVBOX_CAMERA_RIG_FILE="${PROJECT_SOURCE_DIR}/sim/render/vi_sensor_rig.yaml"
  NAVBOX_EUROC_CAM_DIR="${NAVBOX_SHARED_DATA_DIR}/euroc/V1_01_micro/mav0")
navbox_target_defaults(navbox-test-render)
gtest_discover_tests(navbox-test-render DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "${NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED}")

# navbox-render: --help, a rendering, a refusal.
add_test(NAME navbox-render.help COMMAND navbox-render --help)
add_test(NAME navbox-render.room COMMAND navbox-render --scene ${PROJECT_SOURCE_DIR}/sim/scenes/room.obj
         --pose 1,1,1,45 --png ${CMAKE_CURRENT_BINARY_DIR}/navbox-render-room)
add_test(NAME navbox-render.rejects-bad-pose COMMAND navbox-render --scene ${PROJECT_SOURCE_DIR}/sim/scenes/room.obj
         --pose 1,2,x,0)
set_tests_properties(navbox-render.rejects-bad-pose PROPERTIES WILL_FAIL TRUE)
set_tests_properties(navbox-render.help navbox-render.room navbox-render.rejects-bad-pose
                     PROPERTIES ENVIRONMENT "${NAVBOX_RENDER_TEST_ENVIRONMENT}")
