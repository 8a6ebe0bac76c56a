# navbox_sim_render: scenes from OBJ files and stereo cameras rendered
# offscreen by OpenGL through Mesa's EGL surfaceless platform (libEGL and
# libOpenGL of GLVND, not libGL); navbox-render, the tool.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(tinyobjloader REQUIRED)

add_library(navbox_sim_render STATIC
  camera_model.cpp
  depth_resampling.cpp
  distortion_remap.cpp
  egl_offscreen_context.cpp
  gaussian_quantiles.cpp
  gl_api.cpp
  gl_framebuffer.cpp
  gl_scene_mesh.cpp
  obj_scene_loader.cpp
  scene_shader.cpp
  sensor_noise.cpp
  stereo_camera_rig.cpp
  stereo_render_layout.cpp
  stereo_renderer.cpp)
target_include_directories(navbox_sim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_render
  PUBLIC Eigen3::Eigen opencv_core
  PRIVATE OpenGL::OpenGL OpenGL::EGL tinyobjloader::tinyobjloader yaml-cpp opencv_imgcodecs)
navbox_target_defaults(navbox_sim_render)

add_executable(navbox-render navbox_render_main.cpp)
target_link_libraries(navbox-render PRIVATE navbox_sim_render CLI11::CLI11 opencv_imgcodecs)
navbox_target_defaults(navbox-render)
target_link_libraries(navbox-render PRIVATE navbox_sim_world)
target_compile_definitions(navbox-render PRIVATE NAVBOX_DEFAULT_CAMERA_RIG="${CMAKE_CURRENT_SOURCE_DIR}/vi_sensor_rig.yaml")
