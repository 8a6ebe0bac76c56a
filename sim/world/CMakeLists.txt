# navbox_sim_world: the simulated world in virtual time (truth generation for
# the thesis flights, IMU/baro/camera/VO/PRF sensor models), namespace
# navbox::sim.
add_library(navbox_sim_world STATIC
  baro_model.cpp
  camera_trigger.cpp
  carrot_path.cpp
  flip_manoeuvre.cpp
  imu_model.cpp
  imu_noise.cpp
  keyframe_vo_sensor.cpp
  landmark_flight.cpp
  landmark_layout.cpp
  prf_sensor.cpp
  quadrotor_tracker.cpp
  random_fast_reference.cpp
  thesis_flight.cpp
  vision_noise_factor.cpp
  zoh_propagation.cpp)
target_link_libraries(navbox_sim_world PUBLIC navbox_rt_core navbox_driver_adis164xx navbox_driver_adis16470)
navbox_target_defaults(navbox_sim_world)
