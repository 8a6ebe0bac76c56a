# Board files: the reader and validator of boards/<name>/board.toml
# (navbox_board, namespace navbox::board; TOML parsed by toml++). The
# navbox-board-check tool is in tools/board_check (it also reads the vehicle
# file a board names, rt_core/control/vehicle_file.*).
# Start-up code only: nothing here runs in an RT thread.


add_library(navbox_board STATIC
  adis_limits.cpp
  board_config.cpp
  board_error.cpp
  board_file.cpp
  board_print.cpp
  board_reader.cpp
  board_rules.cpp
  device_names.cpp
  device_rules.cpp
  did_you_mean.cpp
  host_check.cpp
  section_reader.cpp
  thread_rules.cpp
  toml_node.cpp)
target_link_libraries(navbox_board PUBLIC navbox_hal PRIVATE tomlplusplus::tomlplusplus)
navbox_target_defaults(navbox_board)
