# rt_core: the RT process' libraries (math, estimation, control, executive)
# and the process itself (link, app).
add_library(navbox_rt_core INTERFACE)
target_include_directories(navbox_rt_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_rt_core INTERFACE Eigen3::Eigen navbox_hal navbox_lr_ins)

# The LR-INS for double and float, compiled once (extern templates in lr_ins.hpp).
add_library(navbox_lr_ins STATIC estimation/lr_ins_double.cpp estimation/lr_ins_float.cpp)
target_include_directories(navbox_lr_ins PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navbox_lr_ins PUBLIC Eigen3::Eigen)
navbox_target_defaults(navbox_lr_ins)

# Counting global operator new/delete (executive/allocation_counter.hpp). An
# OBJECT library, so that every executable linking it gets the replacement
# even when it does not reference a symbol of it: navbox-rt-sim, navbox-sim,
# navbox-wcet and the "no allocation" tests.
add_library(navbox_alloc_counter OBJECT executive/allocation_counter.cpp)
target_link_libraries(navbox_alloc_counter PUBLIC navbox_rt_core)
navbox_target_defaults(navbox_alloc_counter)

foreach(room control link app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
