# Benchmarks (Google Benchmark). Build in Release (-O3) for meaningful numbers:
#   cmake --preset release && cmake --build --preset release --target navbox-bench-ud
#   build/release/tests/bench/navbox-bench-ud --benchmark_min_time=0.05

add_executable(navbox-bench-ud bench_ud.cpp)
target_link_libraries(navbox-bench-ud PRIVATE navbox_rt_core benchmark::benchmark)
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(navbox-bench-ud)
endif()

# Rendered stereo cameras (sim/render): one exposure of the room on one core.
#   build/ci/tests/bench/navbox-bench-render    (one core: LP_NUM_THREADS=0 unless set)
add_executable(navbox-bench-render bench_render.cpp)
target_link_libraries(navbox-bench-render PRIVATE navbox_sim_render benchmark::benchmark)
target_compile_definitions(navbox-bench-render PRIVATE NAVBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/sim/scenes"
                           NAVBOX_CAMERA_RIG_FILE="${PROJECT_SOURCE_DIR}/sim/render/vi_sensor_rig.yaml")
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(navbox-bench-render)
endif()
