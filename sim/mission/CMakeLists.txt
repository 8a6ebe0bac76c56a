# navbox_sim_missions: the scripted missions
# (what the mission daemon would send, and what the world does meanwhile),
# flown by navbox-sim fly in virtual time and by navbox-rt-sim on pc-sim.
add_library(navbox_sim_missions STATIC mission.cpp)
target_include_directories(navbox_sim_missions PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_sim_missions PUBLIC navbox_flight_control navbox_sim_vehicle Eigen3::Eigen)
navbox_target_defaults(navbox_sim_missions)
