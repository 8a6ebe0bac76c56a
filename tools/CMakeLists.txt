# The user programs that measure the RT core: navbox-latency (cyclictest
# style wake-up latency) and navbox-wcet (worst-case execution times).
foreach(room latency wcet)
  add_subdirectory(${room})
endforeach()
