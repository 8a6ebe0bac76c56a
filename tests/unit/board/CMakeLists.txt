#Tests of the board files(hal / board, boards /) : navbox - test - board, and
#navbox - board - check run over every folder in boards /.
add_executable(navbox-test-board test_board_files.cpp test_board_errors.cpp test_board_file_syntax.cpp
                                 test_board_host.cpp)
target_link_libraries(navbox-test-board PRIVATE navbox_board GTest::gtest_main)
target_compile_definitions(navbox-test-board PRIVATE NAVBOX_BOARDS_DIR="${PROJECT_SOURCE_DIR}/boards")
navbox_target_defaults(navbox-test-board)
gtest_discover_tests(navbox-test-board DISCOVERY_TIMEOUT 60)

#Every board folder must pass navbox - board - check(a new folder is picked up at
#the next configure; CONFIGURE_DEPENDS re - globs on every build).
file(GLOB navbox_board_entries CONFIGURE_DEPENDS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/boards/*)
set(navbox_board_dirs "")
foreach(entry IN LISTS navbox_board_entries)
  if(IS_DIRECTORY ${entry})
    list(APPEND navbox_board_dirs ${entry})
  endif()
endforeach()
add_test(NAME navbox-board-check-all COMMAND navbox-board-check --quiet ${navbox_board_dirs})
# The tool must refuse a bad board with exit status 2 (and a missing one).
add_test(NAME navbox-board-check-rejects-missing COMMAND navbox-board-check ${PROJECT_SOURCE_DIR}/boards/does-not-exist)
set_tests_properties(navbox-board-check-rejects-missing PROPERTIES WILL_FAIL TRUE)
add_test(NAME navbox-board-check-help COMMAND navbox-board-check --help)
set_tests_properties(navbox-board-check-help PROPERTIES PASS_REGULAR_EXPRESSION "usage: navbox-board-check")
