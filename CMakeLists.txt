cmake_minimum_required(VERSION 3.25)
project(navbox VERSION 0.1.0 LANGUAGES C CXX)  # C: the code idlc generates for the DDS messages

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NAVBOX_WERROR "Treat warnings as errors" OFF)
option(NAVBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAVBOX_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(NAVBOX_BUILD_TESTS "Build tests, simulations and benchmarks" ON)
# Instruction set of the machine the build runs on, e.g. x86-64-v3 (AVX2, FMA)
# for timing reports on this PC. Empty (the default): the compiler's portable
# baseline (x86-64 = SSE2), what CI and the release binaries use. It applies to
# every translation unit: Eigen code must not mix vector widths.
set(NAVBOX_MARCH "" CACHE STRING "-march value for all targets (empty: compiler default)")
if(NAVBOX_MARCH)
  add_compile_options(-march=${NAVBOX_MARCH})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(NavboxWarnings)
include(NavboxSanitizers)
include(NavboxExecutables)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# The companion's vision (stereo, rectification, calibration files) and the
# rendered cameras of the simulator.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d)
find_package(yaml-cpp REQUIRED)

# Real sensor data beside the repository (README "Data"); tests that read it
# skip with a message when it is absent.
set(NAVBOX_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the large real-sensor datasets (middlebury/, euroc/)")

# The rooms, from the bottom up (README "Layout"; tools/check_layers.py).
add_subdirectory(hal)
add_subdirectory(drivers)
add_subdirectory(rt_core)
add_subdirectory(messages)
add_subdirectory(sim)
add_subdirectory(companion)
add_subdirectory(tools)

# navbox-product: every executable of the rooms above (daemons, tools, the
# simulator), none of the tests'.
foreach(room hal drivers rt_core messages sim companion tools)
  navbox_collect_executables(${CMAKE_CURRENT_SOURCE_DIR}/${room} product)
endforeach()
navbox_executables_target(navbox-product product)

if(NAVBOX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
