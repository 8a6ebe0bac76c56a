# Tests of the vehicle files (rt_core/control/vehicle_file.*, boards/vehicles/):
# the shipped file is exactly FlightControlOptions{}, every key lands in its
# field, hostile files are refused with their messages, navbox-board-check
# reports a board whose vehicle file is missing or bad.
add_executable(navbox-test-vehicle-file test_vehicle_file.cpp)
target_link_libraries(navbox-test-vehicle-file PRIVATE navbox_vehicle_file tomlplusplus::tomlplusplus GTest::gtest_main)
target_compile_definitions(navbox-test-vehicle-file PRIVATE
  NAVBOX_VEHICLES_DIR="${PROJECT_SOURCE_DIR}/boards/vehicles"
  NAVBOX_BOARD_CHECK="$<TARGET_FILE:navbox-board-check>")
add_dependencies(navbox-test-vehicle-file navbox-board-check)
target_include_directories(navbox-test-vehicle-file PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/board)
navbox_target_defaults(navbox-test-vehicle-file)
gtest_discover_tests(navbox-test-vehicle-file DISCOVERY_TIMEOUT 60)
