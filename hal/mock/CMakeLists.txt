# The mock HAL: the mock ports only (SPI device, GPIO lines, CAN bus, clocks, camera),
# namespace navbox::mock. The simulated devices behind them live in sim/.
foreach(port spi gpio can clock camera)
  add_subdirectory(${port})
endforeach()
