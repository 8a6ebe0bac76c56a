# Hardware abstraction layer: the interfaces and the sample vocabulary the
# drivers produce (hal/interfaces, hal/common), the Linux port (hal/linux),
# the board-file reader (hal/board) and the mock ports (hal/mock).
add_library(navbox_hal INTERFACE)
target_include_directories(navbox_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(navbox_hal INTERFACE cxx_std_20)
target_link_libraries(navbox_hal INTERFACE Eigen3::Eigen)  # the sample vocabulary

foreach(room linux board mock)
  add_subdirectory(${room})
endforeach()
