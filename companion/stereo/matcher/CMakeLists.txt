# navbox_stereo_matcher: the FPGA-host boundary (DisparityBackend) and its
# in-process SGM backend.
add_library(navbox_stereo_matcher STATIC cpu_sgm_backend.cpp)
target_link_libraries(navbox_stereo_matcher PUBLIC navbox_stereo_sgm)
navbox_target_defaults(navbox_stereo_matcher)
