# Simulated ADIS16470 (register map behind hal::SpiDevice) for the real
# drivers/adis16470 driver. navbox::sim.
add_library(navbox_mock_adis16470 STATIC adis16470_model.cpp)
target_link_libraries(navbox_mock_adis16470 PUBLIC navbox_hal navbox_rt_core navbox_mock_adis_spi)
navbox_target_defaults(navbox_mock_adis16470)
