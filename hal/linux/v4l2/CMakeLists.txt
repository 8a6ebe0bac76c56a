# navbox_hal_linux_v4l2: hal::Camera on a V4L2 capture device (mmap
# streaming, format negotiation, exposure, gain and trigger controls). The
# kernel is reached only through v4l2_syscalls.cpp.
add_library(navbox_hal_linux_v4l2 STATIC
  v4l2_syscalls.cpp
  v4l2_format.cpp
  v4l2_frame_parser.cpp
  v4l2_controls.cpp
  v4l2_camera.cpp)
target_link_libraries(navbox_hal_linux_v4l2 PUBLIC navbox_hal)
navbox_target_defaults(navbox_hal_linux_v4l2)
