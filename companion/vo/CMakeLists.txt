# navbox-vo: the companion's visual odometry daemon (--source sim for pc-sim).

add_library(navbox_vo_sim STATIC
  sim_vo_daemon.cpp
  sim_vo_source.cpp
  vo_options.cpp)
target_link_libraries(navbox_vo_sim PUBLIC navbox_messages navbox_sim_world PRIVATE CLI11::CLI11)
navbox_target_defaults(navbox_vo_sim)

add_executable(navbox-vo main.cpp)
target_link_libraries(navbox-vo PRIVATE navbox_vo_sim)
navbox_target_defaults(navbox-vo)
