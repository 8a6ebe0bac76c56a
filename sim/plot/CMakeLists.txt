# navbox_plot: dependency-free PNG figures for the simulation and latency reports.
add_library(navbox_plot STATIC
  axis_ticks.cpp
  bitmap_font.cpp
  canvas.cpp
  decimate.cpp
  panel_renderer.cpp
  plot.cpp
  png_writer.cpp)
target_include_directories(navbox_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(navbox_plot PUBLIC cxx_std_20)
navbox_target_defaults(navbox_plot)
