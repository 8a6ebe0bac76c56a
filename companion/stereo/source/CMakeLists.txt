# navbox_stereo_source: recorded stereo sequences (EuRoC / ASL layout) for
# replay through the stereo daemon, a pair of hal::Camera, and the daemon's
# frame-source interface.
add_library(navbox_stereo_source STATIC euroc_stereo_dataset.cpp euroc_frame_source.cpp camera_pair_frame_source.cpp)
target_include_directories(navbox_stereo_source PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_stereo_source PUBLIC opencv_core navbox_hal PRIVATE opencv_imgcodecs)
navbox_target_defaults(navbox_stereo_source)
