# Stand-alone cross check of a toolchain file: builds navbox_board, the
# vehicle-file reader and navbox-board-check alone, for a host that has the cross compiler but not the
# target's libraries (the whole project needs a target Cyclone DDS).
#
#   cmake -S toolchains/check -B build/h-boards-armhf \
#         -DCMAKE_TOOLCHAIN_FILE=$PWD/toolchains/armhf-cortex-a8.cmake
#   cmake --build build/h-boards-armhf -j2
cmake_minimum_required(VERSION 3.25)
project(navbox_toolchain_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(NAVBOX_WERROR ON)
get_filename_component(navbox_root ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
include(${navbox_root}/cmake/NavboxWarnings.cmake)

file(GLOB board_sources ${navbox_root}/hal/board/*.cpp)
add_library(navbox_board STATIC ${board_sources})
target_include_directories(navbox_board PUBLIC ${navbox_root})
navbox_target_defaults(navbox_board)

# The vehicle-file reader the tool also runs: header-only Eigen (the control
# types) from the host, which is the same for every architecture.
find_path(NAVBOX_EIGEN_DIR Eigen/Core PATH_SUFFIXES eigen3 PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(navbox_vehicle_file STATIC ${navbox_root}/rt_core/control/vehicle_file.cpp)
target_include_directories(navbox_vehicle_file PUBLIC ${navbox_root})
target_include_directories(navbox_vehicle_file SYSTEM PUBLIC ${NAVBOX_EIGEN_DIR})
target_link_libraries(navbox_vehicle_file PUBLIC navbox_board)
navbox_target_defaults(navbox_vehicle_file)

add_executable(navbox-board-check ${navbox_root}/tools/board_check/navbox_board_check.cpp)
target_link_libraries(navbox-board-check PRIVATE navbox_board navbox_vehicle_file)
navbox_target_defaults(navbox-board-check)
