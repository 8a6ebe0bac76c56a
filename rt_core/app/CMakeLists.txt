# navbox-rt: the RT process (threads, drivers, LR-INS, DDS link) on a real
# board's Linux devices. navbox_rt_app is the process itself, with its
# hardware behind RtHardware; sim/pc_sim builds the same process on the
# simulated hardware (navbox-rt-sim).
add_library(navbox_rt_app STATIC
  allocation_audit.cpp
  control_task.cpp
  filter_setup.cpp
  filter_task.cpp
  health_report.cpp
  imu_setup.cpp
  imu_task.cpp
  link_task.cpp
  linux_hardware.cpp
  rt_options.cpp
  rt_process.cpp
  static_alignment.cpp
  thread_set.cpp
  trigger_task.cpp)
target_link_libraries(navbox_rt_app PUBLIC
  navbox_rt_core navbox_hal navbox_hal_linux navbox_board
  navbox_driver_adis164xx navbox_driver_adis16470 navbox_driver_camera_trigger navbox_driver_autopilot_can
  navbox_flight_control navbox_vehicle_file navbox_link nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
navbox_target_defaults(navbox_rt_app)

add_executable(navbox-rt main.cpp)
target_link_libraries(navbox-rt PRIVATE navbox_rt_app)
navbox_target_defaults(navbox-rt)
