# ADIS16470 IMU driver, written only against the hal interfaces.
add_library(navbox_driver_adis16470 STATIC adis16470.cpp adis16470_noise.cpp)
target_link_libraries(navbox_driver_adis16470 PUBLIC navbox_hal navbox_driver_adis_spi)
navbox_target_defaults(navbox_driver_adis16470)
