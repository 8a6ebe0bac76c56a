# navbox_sim_autopilot: a frame-level simulated autopilot on the mock CAN bus,
# speaking the autopilot protocol (SimulatedAutopilot).
add_library(navbox_sim_autopilot STATIC simulated_autopilot.cpp)
target_link_libraries(navbox_sim_autopilot PUBLIC navbox_mock_can navbox_autopilot_can_protocol)
navbox_target_defaults(navbox_sim_autopilot)
