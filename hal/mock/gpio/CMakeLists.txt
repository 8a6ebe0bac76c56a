# navbox_mock_gpio: simulated GPIO line request with edge events
# (MockGpioEdgeInput), fed by the simulated camera exposures.
add_library(navbox_mock_gpio STATIC mock_gpio_edge_input.cpp)
target_link_libraries(navbox_mock_gpio PUBLIC navbox_hal)
navbox_target_defaults(navbox_mock_gpio)
