# The SPI pins the simulated ADIS IMUs share (framing, stall, SCLK/mode, MISO faults).
add_library(navbox_sim_adis_spi STATIC adis_spi_port.cpp)
target_link_libraries(navbox_sim_adis_spi PUBLIC navbox_hal)
navbox_target_defaults(navbox_sim_adis_spi)
