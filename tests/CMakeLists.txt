# Tests only: unit tests on the mock ports, scenario runs in virtual time,
# multi-process DDS tests, navbox-rt as a whole, the tools' own tests,
# benchmarks, and the layer check.
include(GoogleTest)
foreach(dir unit unit/world unit/estimation unit/control unit/vehicle unit/executive unit/hal_linux unit/board
            unit/drivers plot bench sim integration rt latency wcet layers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The UD filter's usage example (rt_core/math/examples): built and run.
add_subdirectory(${PROJECT_SOURCE_DIR}/rt_core/math/examples ${CMAKE_CURRENT_BINARY_DIR}/examples/ud)
