# Register access the ADIS IMU drivers share.
add_library(navbox_driver_adis_spi STATIC adis_register_io.cpp)
target_link_libraries(navbox_driver_adis_spi PUBLIC navbox_hal)
navbox_target_defaults(navbox_driver_adis_spi)
