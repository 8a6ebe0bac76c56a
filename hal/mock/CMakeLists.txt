# The mock HAL. navbox_sim_world: the simulated world in virtual time
# (truth generation for the thesis flights, IMU/baro/camera/VO/PRF sensor
# models), namespace navbox::sim. Depends on Eigen and rt_core headers only.
add_library(navbox_sim_world STATIC
  world/baro_model.cpp
  world/camera_trigger.cpp
  world/carrot_path.cpp
  world/flip_manoeuvre.cpp
  world/imu_model.cpp
  world/imu_noise.cpp
  world/keyframe_vo_sensor.cpp
  world/landmark_flight.cpp
  world/landmark_layout.cpp
  world/prf_sensor.cpp
  world/quadrotor_tracker.cpp
  world/random_fast_reference.cpp
  world/thesis_flight.cpp
  world/vision_noise_factor.cpp
  world/zoh_propagation.cpp)
target_include_directories(navbox_sim_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_world PUBLIC Eigen3::Eigen)
target_compile_features(navbox_sim_world PUBLIC cxx_std_20)
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(navbox_sim_world)
endif()

add_subdirectory(devices)
add_subdirectory(vehicle)
add_subdirectory(mission)
