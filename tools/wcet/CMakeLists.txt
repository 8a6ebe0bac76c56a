# navbox-wcet: worst-case execution time report of the LR-INS RT steps at full
# capacity. Meaningful numbers need a Release build:
#   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release && cmake --build build/release --target navbox-wcet
#   build/release/tools/wcet/navbox-wcet --json wcet.json --markdown wcet.md
include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h NAVBOX_HAVE_CALLGRIND_H)

add_executable(navbox-wcet
  main.cpp
  wcet_options.cpp
  measurement_env.cpp
  callgrind_probe.cpp
  wcet_report.cpp)
target_link_libraries(navbox-wcet PRIVATE navbox_rt_core navbox_sim_world navbox_alloc_counter CLI11::CLI11
                                          nlohmann_json::nlohmann_json)
target_compile_definitions(navbox-wcet PRIVATE NAVBOX_WCET_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(NAVBOX_HAVE_CALLGRIND_H)
  target_compile_definitions(navbox-wcet PRIVATE NAVBOX_WCET_HAVE_CALLGRIND=1)
endif()
navbox_target_defaults(navbox-wcet)
