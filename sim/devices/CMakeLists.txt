# The simulated devices that plug into the mock ports (the real drivers run
# against them): one folder each.
foreach(device adis_spi adis16407 adis16470 autopilot)
  add_subdirectory(${device})
endforeach()
