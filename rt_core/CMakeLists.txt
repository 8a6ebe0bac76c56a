# rt_core: the RT process' libraries (math, estimation, ...).
add_library(navbox_rt_core INTERFACE)
target_include_directories(navbox_rt_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_rt_core INTERFACE Eigen3::Eigen navbox_lr_ins)

# The LR-INS for double and float, compiled once (extern templates in lr_ins.hpp).
add_library(navbox_lr_ins STATIC estimation/lr_ins.cpp)
target_include_directories(navbox_lr_ins PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_lr_ins PUBLIC Eigen3::Eigen)
navbox_target_defaults(navbox_lr_ins)

foreach(room executive control link app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
