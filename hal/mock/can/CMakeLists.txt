# navbox_mock_can: a simulated CAN segment whose endpoints are hal::CanBus
# (MockCanBus); the simulated autopilot (sim/devices/autopilot) is one of them.
add_library(navbox_mock_can STATIC mock_can_bus.cpp)
target_link_libraries(navbox_mock_can PUBLIC navbox_hal Threads::Threads)
navbox_target_defaults(navbox_mock_can)
