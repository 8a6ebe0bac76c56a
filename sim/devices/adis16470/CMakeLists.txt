# Simulated ADIS16470 (register map behind the mock SPI port, mock::SpiChip) for the real
# drivers/adis16470 driver. navbox::sim.
add_library(navbox_sim_adis16470 STATIC adis16470_model.cpp)
target_link_libraries(navbox_sim_adis16470 PUBLIC navbox_hal navbox_mock_spi navbox_sim_adis_spi)
navbox_target_defaults(navbox_sim_adis16470)
