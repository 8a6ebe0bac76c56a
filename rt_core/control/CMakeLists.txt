# rt_core/control: the control thread's pieces (Paper 3 §4.5, Paper 2 §2.2).
#   navbox_control            position controller (eq. 50) and reference generator
#   navbox_flight_supervision low-level state machine, fusion monitor, emergency descent
#   navbox_flight_control     FlightControl: all of them as the control thread runs them
function(navbox_control_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen)
  target_compile_features(${name} PUBLIC cxx_std_20)
  navbox_target_defaults(${name})
endfunction()

navbox_control_library(navbox_control position_controller.cpp reference_generator.cpp)
navbox_control_library(navbox_flight_supervision low_level_state_machine.cpp fusion_monitor.cpp
                       emergency_descent.cpp)
navbox_control_library(navbox_flight_control flight_control.cpp)
target_link_libraries(navbox_flight_control PUBLIC navbox_control navbox_flight_supervision)

# The vehicle file (boards/vehicles/<name>.toml) -> FlightControlOptions, read
# with the board file's machinery (navbox_board, toml++). Start-up code only:
# not linked into the RT libraries above.
navbox_control_library(navbox_vehicle_file vehicle_file.cpp)
target_link_libraries(navbox_vehicle_file PUBLIC navbox_flight_control navbox_board
                      PRIVATE tomlplusplus::tomlplusplus)
