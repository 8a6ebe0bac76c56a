# The LR-INS on the dense reference covariance, compiled once per scalar type.
add_library(navbox_dense_lr_ins STATIC dense_lr_ins_double.cpp dense_lr_ins_float.cpp)
target_link_libraries(navbox_dense_lr_ins PUBLIC navbox_rt_core)
navbox_target_defaults(navbox_dense_lr_ins)

# The estimation scenarios in virtual time (Paper 3 §5, Paper 4 §4): a library
# used by navbox-sim and by the scenario tests.
add_library(navbox_sim_scenarios STATIC
  flight_report.cpp
  flight_scenario.cpp
  landmark_report.cpp
  landmark_scenario.cpp
  landmark_variant_naive_double.cpp
  landmark_variant_naive_float.cpp
  landmark_variant_ud_double.cpp
  landmark_variant_ud_float.cpp
  report_figure.cpp
  tum_trajectory.cpp)
target_link_libraries(navbox_sim_scenarios PUBLIC navbox_rt_core navbox_dense_lr_ins navbox_sim_world navbox_plot_data navbox_alloc_counter
                                                  nlohmann_json::nlohmann_json)
navbox_target_defaults(navbox_sim_scenarios)

# The missions, flown closed loop in virtual time (navbox-sim fly).
add_library(navbox_sim_flight STATIC closed_loop_flight.cpp fly_metrics.cpp fly_report.cpp)
target_link_libraries(navbox_sim_flight PUBLIC navbox_sim_scenarios navbox_sim_missions
                                               navbox_mock_can navbox_sim_autopilot navbox_driver_autopilot_can)
navbox_target_defaults(navbox_sim_flight)

add_executable(navbox-sim
  main.cpp
  command_flight.cpp
  command_fly.cpp
  command_landmark.cpp
  command_montecarlo.cpp)
target_link_libraries(navbox-sim PRIVATE navbox_sim_scenarios navbox_sim_flight CLI11::CLI11 Threads::Threads)
navbox_target_defaults(navbox-sim)
