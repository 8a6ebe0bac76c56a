# Tests only: unit tests on the mock ports, scenario runs in virtual time,
# multi-process DDS tests, navbox-rt as a whole, the tools' own tests,
# benchmarks, and the layer check.
include(GoogleTest)
foreach(dir unit unit/world unit/estimation unit/control unit/vehicle unit/executive unit/hal_linux unit/board
            unit/drivers plots bench sim integration rt latency wcet layers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
