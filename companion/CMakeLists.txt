# Companion daemons (Linux, not RT).
add_subdirectory(vo)
add_subdirectory(stereo)
