# navbox-rt-sim: navbox-rt's process (navbox_rt_app) on the pc-sim board's
# simulated hardware: the world thread, the simulated IMU chip of the board's
# model behind the mock SPI port, camera exposures on a mock GPIO line, the
# simulated autopilot on the mock CAN bus, and the missions.
add_library(navbox_pc_sim STATIC
  mission_flight.cpp
  pc_sim_hardware.cpp
  pc_sim_rt_hardware.cpp
  pc_sim_truth.cpp
  world_task.cpp)
target_link_libraries(navbox_pc_sim PUBLIC
  navbox_rt_app navbox_sim_adis16407 navbox_sim_adis16470 navbox_mock_gpio navbox_sim_autopilot
  navbox_sim_world navbox_sim_missions)
navbox_target_defaults(navbox_pc_sim)

add_executable(navbox-rt-sim main.cpp)
target_link_libraries(navbox-rt-sim PRIVATE navbox_pc_sim navbox_alloc_counter)
navbox_target_defaults(navbox-rt-sim)
