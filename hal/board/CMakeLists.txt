# Board files: the reader and validator of boards/<name>/board.toml
# (navbox_board, namespace navbox::board; TOML parsed by toml++) and the
# navbox-board-check tool (command line by CLI11).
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

add_executable(navbox-board-check navbox_board_check.cpp)
target_link_libraries(navbox-board-check PRIVATE navbox_board CLI11::CLI11)
navbox_target_defaults(navbox-board-check)
