# Simulated devices at their own interfaces (the real drivers run against
# them): one folder each.
foreach(device adis_spi adis16407 adis16470 gpio can clock)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${device}/CMakeLists.txt)
    add_subdirectory(${device})
  endif()
endforeach()
