# navbox_driver_camera_trigger: camera trigger capture over any
# hal::GpioEdgeInput (CameraTriggerCapture).
add_library(navbox_driver_camera_trigger STATIC camera_trigger_capture.cpp)
target_link_libraries(navbox_driver_camera_trigger PUBLIC navbox_hal)
navbox_target_defaults(navbox_driver_camera_trigger)
