# navbox_link: the link thread's bridge between navbox-rt's SPSC rings and
# Cyclone DDS (DdsLink; non-RT link thread only), on the shared messages.
add_library(navbox_link STATIC dds_link.cpp)
target_link_libraries(navbox_link PUBLIC navbox_messages navbox_rt_core)
navbox_target_defaults(navbox_link)
