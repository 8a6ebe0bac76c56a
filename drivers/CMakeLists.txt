# Device drivers, written only against the hal interfaces.
foreach(driver adis_spi adis164xx adis16470 camera_trigger autopilot_can)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt)
    add_subdirectory(${driver})
  endif()
endforeach()
