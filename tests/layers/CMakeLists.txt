# The layers of the README hold: no #include goes up a layer, the check itself
# catches one that does, and navbox-rt for real boards links no simulator code.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes-go-down
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.check-catches-an-upward-include
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_catches.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layers.NoSimulatorInNavboxRt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_simulator.sh $<TARGET_FILE:navbox-rt>)
