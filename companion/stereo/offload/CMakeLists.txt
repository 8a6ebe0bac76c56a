# navbox_stereo_offload: the offload backend of the FPGA-host boundary (the
# host side: shared-memory region, accelerator process, OffloadSgmBackend)
# and navbox-stereo-accel, the matcher in the FPGA card's place. The
# accelerator is written beside navbox-stereo, where the backend looks for it
# by default.
add_library(navbox_stereo_offload STATIC
  accelerator_process.cpp
  offload_region.cpp
  offload_sgm_backend.cpp
  semaphore_wait.cpp
  shared_memory_mapping.cpp)
target_link_libraries(navbox_stereo_offload PUBLIC navbox_stereo_matcher navbox_stereo_sgm Threads::Threads)
navbox_target_defaults(navbox_stereo_offload)

add_executable(navbox-stereo-accel accelerator_main.cpp accelerator_loop.cpp)
target_link_libraries(navbox-stereo-accel PRIVATE navbox_stereo_offload CLI11::CLI11)
set_target_properties(navbox-stereo-accel PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/..")
navbox_target_defaults(navbox-stereo-accel)
