# navbox-latency: cyclictest-compatible wake-up latency of navbox's own RT
# thread machinery (hal/linux PosixRtThread + rt_core/executive PeriodicTimer
# and DeadlineMonitor), with the thesis load, an LR-INS load thread and a
# Fig. 6 style histogram plot (plot_latency.py, matplotlib). compare_cyclictest.sh runs it beside cyclictest.

# The tool's testable parts (also linked by navbox-test-executive).
add_library(navbox_latency_core STATIC
  latency_options.cpp
  cyclic_measurement.cpp
  latency_report.cpp
  histogram_plot.cpp)
target_include_directories(navbox_latency_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(navbox_latency_core PUBLIC navbox_rt_core navbox_hal_linux navbox_plot_data nlohmann_json::nlohmann_json
                                          Threads::Threads PRIVATE CLI11::CLI11)
target_compile_definitions(navbox_latency_core PRIVATE
                           NAVBOX_LATENCY_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_latency.py")
navbox_target_defaults(navbox_latency_core)

add_executable(navbox-latency
  main.cpp
  load_generator.cpp
  whetstone.cpp
  filter_load.cpp)
target_link_libraries(navbox-latency PRIVATE navbox_latency_core navbox_sim_world)
navbox_target_defaults(navbox-latency)
