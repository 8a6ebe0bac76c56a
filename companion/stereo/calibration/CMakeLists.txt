# navbox_stereo_calibration: the stereo pair's calibration from Kalibr
# camchain and EuRoC sensor.yaml files, its validation, and rectification by
# fixed-point lookup tables.
add_library(navbox_stereo_calibration STATIC
  calibration_error.cpp
  yaml_file.cpp
  camera_file_fields.cpp
  calibration_validation.cpp
  kalibr_camchain.cpp
  euroc_sensor_yaml.cpp
  stereo_calibration_file.cpp
  fixed_point_remap.cpp
  stereo_rectifier.cpp)
target_include_directories(navbox_stereo_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_stereo_calibration PUBLIC opencv_core opencv_imgproc opencv_calib3d PRIVATE yaml-cpp)
navbox_target_defaults(navbox_stereo_calibration)
