# navbox_mock_spi: the mock SPI port (MockSpiDevice routes to a mock::SpiChip).
add_library(navbox_mock_spi STATIC mock_spi_device.cpp)
target_link_libraries(navbox_mock_spi PUBLIC navbox_hal)
navbox_target_defaults(navbox_mock_spi)
