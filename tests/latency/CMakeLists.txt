# navbox-latency keeps working: its options, histogram, JSON and plot, and
# the comparison script beside cyclictest.
# Keeps the tool working: 200 cycles at 1 kHz (SCHED_FIFO when granted, else
# best effort), the histogram, the JSON file and the plot of that histogram.
add_test(NAME navbox-latency-short
         COMMAND navbox-latency -l 200 -i 1000 -p 80 -m -q -h 200
                 --histfile ${CMAKE_CURRENT_BINARY_DIR}/latency-short.hist
                 --json ${CMAKE_CURRENT_BINARY_DIR}/latency-short.json)
# The plot through tools/latency/plot_latency.py: the PNG is checked, and the
# script draws it again from the data navbox-latency wrote beside it.
add_test(NAME navbox-latency-plot
         COMMAND ${NAVBOX_PYTHON} ${PROJECT_SOURCE_DIR}/tests/plots/check_plot_outputs.py --python ${NAVBOX_PYTHON}
                 --png ${CMAKE_CURRENT_BINARY_DIR}/latency-short.png
                 --standalone ${PROJECT_SOURCE_DIR}/tools/latency/plot_latency.py
                              ${CMAKE_CURRENT_BINARY_DIR}/latency-short_histograms.json
                              ${CMAKE_CURRENT_BINARY_DIR}/latency-again.png
                 -- $<TARGET_FILE:navbox-latency> --plot ${CMAKE_CURRENT_BINARY_DIR}/latency-short.png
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
             COMMAND bash ${PROJECT_SOURCE_DIR}/tools/latency/compare_cyclictest.sh ${flag} -D 1 --no-load
                     --navbox $<TARGET_FILE:navbox-latency> --out ${CMAKE_CURRENT_BINARY_DIR}/compare-${mode})
    set_tests_properties(navbox-latency-compare-${mode} PROPERTIES
                         PASS_REGULAR_EXPRESSION "ratio navbox/cyclictest [0-9]" TIMEOUT 60)
  endforeach()
endif()
