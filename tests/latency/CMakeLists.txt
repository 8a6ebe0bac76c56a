# navbox-latency: cyclictest-compatible wake-up latency of navbox's own RT
# thread machinery (hal/linux PosixRtThread + rt_core/executive PeriodicTimer
# and DeadlineMonitor), with the thesis load, an LR-INS load thread and a
# Fig. 6 style histogram plot. compare_cyclictest.sh runs it beside cyclictest.

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The tool's testable parts (also linked by navbox-test-executive).
add_library(navbox_latency_core STATIC
  latency_options.cpp
  cyclic_measurement.cpp
  latency_report.cpp
  histogram_plot.cpp)
target_include_directories(navbox_latency_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(navbox_latency_core PUBLIC navbox_rt_core navbox_hal_linux navbox_plot nlohmann_json::nlohmann_json
                                          Threads::Threads PRIVATE CLI11::CLI11)
navbox_target_defaults(navbox_latency_core)

add_executable(navbox-latency
  main.cpp
  load_generator.cpp
  whetstone.cpp
  filter_load.cpp)
target_link_libraries(navbox-latency PRIVATE navbox_latency_core navbox_sim_world)
navbox_target_defaults(navbox-latency)

# Keeps the tool working: 200 cycles at 1 kHz (SCHED_FIFO when granted, else
# best effort), the histogram, the JSON file and the plot of that histogram.
add_test(NAME navbox-latency-short
         COMMAND navbox-latency -l 200 -i 1000 -p 80 -m -q -h 200
                 --histfile ${CMAKE_CURRENT_BINARY_DIR}/latency-short.hist
                 --json ${CMAKE_CURRENT_BINARY_DIR}/latency-short.json)
add_test(NAME navbox-latency-plot
         COMMAND navbox-latency --plot ${CMAKE_CURRENT_BINARY_DIR}/latency-short.png
                 --plot-input ${CMAKE_CURRENT_BINARY_DIR}/latency-short.hist:navbox-latency)
set_tests_properties(navbox-latency-short PROPERTIES FIXTURES_SETUP navbox_latency_hist)
set_tests_properties(navbox-latency-plot PROPERTIES FIXTURES_REQUIRED navbox_latency_hist)
add_test(NAME navbox-latency-bad-option COMMAND navbox-latency -x)
set_tests_properties(navbox-latency-bad-option PROPERTIES WILL_FAIL TRUE)

# The comparison script in both modes, briefly and without the load: both
# tools run, both summaries are read and the ratio is printed.
find_program(NAVBOX_CYCLICTEST cyclictest)
if(NAVBOX_CYCLICTEST)
  foreach(mode sequential concurrent)
    set(flag "")
    if(mode STREQUAL "concurrent")
      set(flag "--concurrent")
    endif()
    add_test(NAME navbox-latency-compare-${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cyclictest.sh ${flag} -D 1 --no-load
                     --navbox $<TARGET_FILE:navbox-latency> --out ${CMAKE_CURRENT_BINARY_DIR}/compare-${mode})
    set_tests_properties(navbox-latency-compare-${mode} PROPERTIES
                         PASS_REGULAR_EXPRESSION "ratio navbox/cyclictest [0-9]" TIMEOUT 60)
  endforeach()
endif()
