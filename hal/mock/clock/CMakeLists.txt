# navbox_mock_clock: virtual time for lock-step simulation (VirtualClock).
add_library(navbox_mock_clock STATIC virtual_clock.cpp)
target_link_libraries(navbox_mock_clock PUBLIC navbox_hal)
navbox_target_defaults(navbox_mock_clock)
