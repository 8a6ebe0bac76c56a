# navbox_sim_vehicle: the simulated quadrotor behind the mock CAN bus
# (attitude autopilot with its own IMU and estimate, motors, rigid body with
# drag, wind, ground contact), namespace navbox::sim. Produces the TruthState
# that the world's sensors (navbox_sim_world) consume.
add_library(navbox_sim_vehicle STATIC
  attitude_autopilot.cpp
  autopilot_imu.cpp
  complementary_attitude_filter.cpp
  ground_contact.cpp
  landing_gear.cpp
  motor_mixer.cpp
  simulated_quadrotor.cpp
  wind_model.cpp)
target_include_directories(navbox_sim_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_vehicle PUBLIC navbox_sim_world Eigen3::Eigen)
target_compile_features(navbox_sim_vehicle PUBLIC cxx_std_20)
navbox_target_defaults(navbox_sim_vehicle)
