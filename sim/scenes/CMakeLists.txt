# The shipped OBJ scenes (README.md) and navbox-scene-gen, which writes them.
add_executable(navbox-scene-gen generator/main.cpp generator/noise_texture.cpp generator/obj_writer.cpp
  generator/scene_layouts.cpp)
target_include_directories(navbox-scene-gen PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox-scene-gen PRIVATE navbox_sim_missions CLI11::CLI11 opencv_core opencv_imgcodecs Eigen3::Eigen)
navbox_target_defaults(navbox-scene-gen)
