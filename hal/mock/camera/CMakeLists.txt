# navbox_mock_camera: the mock camera port (MockCamera renders through the
# mock::CameraSource attached to it).
add_library(navbox_mock_camera STATIC mock_camera.cpp)
target_link_libraries(navbox_mock_camera PUBLIC navbox_hal)
navbox_target_defaults(navbox_mock_camera)
