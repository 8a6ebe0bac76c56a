# The user programs that measure the RT core: navbox-latency (cyclictest
# style wake-up latency) and navbox-wcet (worst-case execution times); and
# navbox-board-check (board and vehicle files).
foreach(room latency wcet board_check)
  add_subdirectory(${room})
endforeach()
