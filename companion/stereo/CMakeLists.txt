# The stereo daemon's libraries.
add_subdirectory(calibration)
add_subdirectory(source)
