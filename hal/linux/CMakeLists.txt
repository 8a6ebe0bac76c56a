# navbox_hal_linux: the Linux port of the HAL (namespace
# navbox::hal::linux_port): CLOCK_MONOTONIC clock, spidev, GPIO character
# device uAPI v2 edge input, SocketCAN, POSIX RT threads and mlockall.
add_library(navbox_hal_linux STATIC
  linux_clock.cpp
  spidev_transfer.cpp
  spidev_device.cpp
  gpio_v2_event_parser.cpp
  gpio_v2_line_request.cpp
  gpio_v2_edge_input.cpp
  can_frame_codec.cpp
  can_error_frame.cpp
  can_restart_request.cpp
  rx_queue_overflow.cpp
  socket_can.cpp
  posix_rt_thread.cpp)
target_link_libraries(navbox_hal_linux PUBLIC navbox_hal Threads::Threads)
navbox_target_defaults(navbox_hal_linux)
add_subdirectory(v4l2)
