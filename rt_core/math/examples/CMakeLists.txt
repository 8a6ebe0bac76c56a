# The UD filter's usage example. Added by tests/CMakeLists.txt, so that ctest
# builds and runs it (it fails on a refused call or an invalid factor).
add_executable(navbox-example-ud ud_filter_example.cpp)
target_link_libraries(navbox-example-ud PRIVATE navbox_rt_core)
navbox_target_defaults(navbox-example-ud)
add_test(NAME UdFilterExample COMMAND navbox-example-ud)
