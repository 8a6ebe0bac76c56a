# The stereo daemon's room: the SGM matcher (sgm/), calibration and
# rectification (calibration/), frame sources (source/), the FPGA-host
# boundary's backends (matcher/, offload/), the daemon's loop and outputs
# (daemon/) and navbox-stereo.
add_subdirectory(sgm)
add_subdirectory(calibration)
add_subdirectory(source)
add_subdirectory(matcher)
add_subdirectory(offload)
add_subdirectory(daemon)

add_library(navbox_stereo_io STATIC pfm_io.cpp grey_image_file.cpp)
target_link_libraries(navbox_stereo_io PUBLIC navbox_stereo_sgm ${OpenCV_LIBS})
target_include_directories(navbox_stereo_io PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
navbox_target_defaults(navbox_stereo_io)

# navbox-stereo run: the daemon's command line and start-up.
add_library(navbox_stereo_run_command STATIC run_options.cpp run_command.cpp)
target_link_libraries(navbox_stereo_run_command PUBLIC navbox_stereo_daemon CLI11::CLI11)
navbox_target_defaults(navbox_stereo_run_command)

add_executable(navbox-stereo main.cpp match_command.cpp)
target_link_libraries(navbox-stereo PRIVATE navbox_stereo_io navbox_stereo_run_command CLI11::CLI11 nlohmann_json::nlohmann_json)
navbox_target_defaults(navbox-stereo)
# --backend offload starts the accelerator beside it.
add_dependencies(navbox-stereo navbox-stereo-accel)
