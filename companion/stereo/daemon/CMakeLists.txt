# navbox_stereo_daemon: the stereo daemon's loop (source -> rectifier ->
# disparity backend -> outputs), its DDS and PNG outputs, the backend choice
# and the run report.
add_library(navbox_stereo_daemon STATIC
  stereo_loop.cpp
  dds_stereo_publisher.cpp
  png_stereo_writer.cpp
  disparity_backend_choice.cpp
  run_report.cpp)
target_include_directories(navbox_stereo_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_stereo_daemon
  PUBLIC navbox_stereo_calibration navbox_stereo_matcher navbox_stereo_offload navbox_stereo_source navbox_messages
         nlohmann_json::nlohmann_json opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs)
navbox_target_defaults(navbox_stereo_daemon)
