# Benchmarks (Google Benchmark). Build in Release (-O3) for meaningful numbers:
#   cmake --preset release && cmake --build --preset release --target navbox-bench-ud
#   build/release/tests/bench/navbox-bench-ud --benchmark_min_time=0.05

add_executable(navbox-bench-ud bench_ud.cpp)
target_link_libraries(navbox-bench-ud PRIVATE navbox_rt_core benchmark::benchmark)
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(navbox-bench-ud)
endif()

# navbox-bench-stereo: the SGM matcher beside OpenCV StereoSGBM (HH, SGBM,
# 3WAY) at 752x480, 128 disparities (a timing table, not a test):
#   build/ci/tests/bench/navbox-bench-stereo --repeat 10 --threads 2 --json out/stereo_bench.json
add_executable(navbox-bench-stereo bench_stereo.cpp)
target_link_libraries(navbox-bench-stereo PRIVATE navbox_stereo_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(navbox-bench-stereo PRIVATE NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
navbox_target_defaults(navbox-bench-stereo)
add_test(NAME StereoBenchSmoke COMMAND navbox-bench-stereo --repeat 1 --threads 1 --disparities 64)

# navbox-bench-stereo-backends: the cpu and offload backends of the FPGA-host
# boundary fed as the stereo daemon feeds them (pipeline kept full): pairs/s,
# latency p50/p99/max and CPU load of this process and of the accelerator
# (a timing table, not a test):
#   build/ci/tests/bench/navbox-bench-stereo-backends --pairs 60 --threads 1 2 --json out/stereo_backends.json
add_executable(navbox-bench-stereo-backends bench_stereo_backends.cpp)
target_link_libraries(navbox-bench-stereo-backends PRIVATE navbox_stereo_offload navbox_stereo_io CLI11::CLI11
                                                           nlohmann_json::nlohmann_json)
target_compile_definitions(navbox-bench-stereo-backends PRIVATE
  NAVBOX_STEREO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  NAVBOX_STEREO_ACCEL_PATH="$<TARGET_FILE:navbox-stereo-accel>")
add_dependencies(navbox-bench-stereo-backends navbox-stereo-accel)
navbox_target_defaults(navbox-bench-stereo-backends)
add_test(NAME StereoBackendsBenchSmoke
         COMMAND navbox-bench-stereo-backends --pairs 4 --width 160 --height 96 --disparities 32 --threads 1 2)

# Rendered stereo cameras (sim/render): one exposure of the room on one core.
#   build/ci/tests/bench/navbox-bench-render    (one core: LP_NUM_THREADS=0 unless set)
add_executable(navbox-bench-render bench_render.cpp)
target_link_libraries(navbox-bench-render PRIVATE navbox_sim_render benchmark::benchmark)
target_compile_definitions(navbox-bench-render PRIVATE NAVBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/sim/scenes"
                           NAVBOX_CAMERA_RIG_FILE="${PROJECT_SOURCE_DIR}/sim/render/vi_sensor_rig.yaml")
if(COMMAND navbox_target_defaults)
  navbox_target_defaults(navbox-bench-render)
endif()
