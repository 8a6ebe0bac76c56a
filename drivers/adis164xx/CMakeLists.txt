# ADIS16400/16405/16407 IMU driver, written only against the hal interfaces.
add_library(navbox_driver_adis164xx STATIC adis164xx.cpp adis164xx_diag.cpp adis16407_noise.cpp)
target_link_libraries(navbox_driver_adis164xx PUBLIC navbox_hal navbox_driver_adis_spi)
navbox_target_defaults(navbox_driver_adis164xx)
