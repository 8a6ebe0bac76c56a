# The simulator (like ArduPilot's libraries/SITL beside AP_HAL_SITL): the
# world, the vehicle, the missions, the scenes and the rendered cameras
# (render, scenes), the simulated devices behind the mock
# ports, the pc-sim hardware under navbox-rt's process (navbox-rt-sim) and the
# virtual-time simulations (navbox-sim). Nothing in the product uses it.
foreach(room world vehicle mission devices pc_sim plots scenarios render scenes)
  add_subdirectory(${room})
endforeach()
