# navbox-board-check: board folders (hal/board) and the vehicle files they
# name (rt_core/control/vehicle_file.*); command line by CLI11.
add_executable(navbox-board-check navbox_board_check.cpp)
target_link_libraries(navbox-board-check PRIVATE navbox_board navbox_vehicle_file CLI11::CLI11)
navbox_target_defaults(navbox-board-check)
