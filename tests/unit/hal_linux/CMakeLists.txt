# Unit tests of the Linux HAL port (hal/linux). The CAN and GPIO v2 kernel
# paths are exercised through their fd boundary (socketpair / pipe); the RT
# thread tests need root for SCHED_FIFO and skip otherwise.
add_executable(navbox-test-hal-linux
  test_linux_clock.cpp
  test_spidev.cpp
  test_gpio_v2.cpp
  test_can.cpp
  test_posix_rt_thread.cpp)
target_link_libraries(navbox-test-hal-linux PRIVATE navbox_hal_linux navbox_alloc_counter
                                                    GTest::gtest_main)
navbox_target_defaults(navbox-test-hal-linux)
gtest_discover_tests(navbox-test-hal-linux DISCOVERY_TIMEOUT 60)

# The V4L2 camera against a fake capture device behind its system-call
# boundary (no vivid module on this kernel).
add_executable(navbox-test-hal-linux-v4l2 test_v4l2_camera.cpp)
target_link_libraries(navbox-test-hal-linux-v4l2 PRIVATE navbox_hal_linux_v4l2 navbox_alloc_counter
                                                         GTest::gtest_main)
navbox_target_defaults(navbox-test-hal-linux-v4l2)
gtest_discover_tests(navbox-test-hal-linux-v4l2 DISCOVERY_TIMEOUT 60)
