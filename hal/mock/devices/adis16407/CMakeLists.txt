# Simulated ADIS16407 (register map behind hal::SpiDevice) for the real
# drivers/adis164xx driver. navbox::sim.
add_library(navbox_mock_adis16407 STATIC adis16407_model.cpp)
target_link_libraries(navbox_mock_adis16407 PUBLIC navbox_hal navbox_rt_core navbox_mock_adis_spi)
navbox_target_defaults(navbox_mock_adis16407)
