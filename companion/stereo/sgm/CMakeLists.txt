# navbox_stereo_sgm: the SGM matcher (no OpenCV). One file per stage; the
# AVX2 kernels alone are compiled with -mavx2 and run after a CPU check.
add_library(navbox_stereo_sgm STATIC
  census_transform_scalar.cpp
  census_transform_sse2.cpp
  consistency_check.cpp
  disparity_conversion.cpp
  matching_cost_neon.cpp
  matching_cost_scalar.cpp
  matching_cost_sse2.cpp
  path_aggregation_neon.cpp
  path_aggregation_scalar.cpp
  path_aggregation_sse2.cpp
  path_sweeps.cpp
  segment_filter.cpp
  sgm_kernels.cpp
  sgm_matcher.cpp
  sgm_options.cpp
  simd_path.cpp
  winner_takes_all_scalar.cpp
  winner_takes_all_sse2.cpp
  worker_pool.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(avx2_sources matching_cost_avx2.cpp path_aggregation_avx2.cpp winner_takes_all_avx2.cpp)
  target_sources(navbox_stereo_sgm PRIVATE ${avx2_sources})
  set_source_files_properties(${avx2_sources} PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
endif()
target_include_directories(navbox_stereo_sgm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_stereo_sgm PUBLIC Threads::Threads)
navbox_target_defaults(navbox_stereo_sgm)
