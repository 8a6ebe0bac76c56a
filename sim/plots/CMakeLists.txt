# navbox_plot_data: the CSV columns a report's figure needs and running its
# matplotlib script (the scripts of this folder; tools/latency has its own).
add_library(navbox_plot_data STATIC csv_columns.cpp plot_script.cpp)
target_include_directories(navbox_plot_data PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(navbox_plot_data PRIVATE NAVBOX_PLOT_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}")
navbox_target_defaults(navbox_plot_data)

# The interpreter of the scripts: Debian's, for which apt installs
# python3-matplotlib, where there is one (a python3 earlier on PATH, such as
# pyenv's, usually lacks it); otherwise python3 from PATH.
if(EXISTS /usr/bin/python3)
  set(navbox_python_default /usr/bin/python3)
else()
  set(navbox_python_default python3)
endif()
set(NAVBOX_PYTHON "${navbox_python_default}" CACHE STRING
    "the python3 that runs the matplotlib scripts of --plot (and the scripts' tests)")
target_compile_definitions(navbox_plot_data PRIVATE NAVBOX_PYTHON="${NAVBOX_PYTHON}")
