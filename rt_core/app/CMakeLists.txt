# navbox-rt: the RT process (threads, drivers, LR-INS, DDS link) and, for the
# pc-sim board, the simulated hardware it runs against.
add_library(navbox_rt_app STATIC
  allocation_audit.cpp
  control_task.cpp
  filter_setup.cpp
  filter_task.cpp
  health_report.cpp
  imu_setup.cpp
  imu_task.cpp
  link_task.cpp
  mission_flight.cpp
  pc_sim_hardware.cpp
  pc_sim_truth.cpp
  rt_options.cpp
  rt_process.cpp
  static_alignment.cpp
  trigger_task.cpp
  world_task.cpp)
target_link_libraries(navbox_rt_app PUBLIC
  navbox_rt_core navbox_hal navbox_hal_linux navbox_board
  navbox_driver_adis164xx navbox_driver_adis16470 navbox_driver_camera_trigger navbox_driver_autopilot_can
  navbox_mock_adis16407 navbox_mock_adis16470 navbox_mock_gpio navbox_mock_can navbox_sim_world navbox_sim_missions
  navbox_flight_control
  navbox_link Threads::Threads)
navbox_target_defaults(navbox_rt_app)

add_executable(navbox-rt main.cpp)
target_link_libraries(navbox-rt PRIVATE navbox_rt_app)
navbox_target_defaults(navbox-rt)
