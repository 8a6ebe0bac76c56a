# Tests only: unit tests on the mock ports, scenario runs in virtual time,
# multi-process DDS tests, navbox-rt as a whole, the tools' own tests,
# benchmarks, and the layer check. Each folder's tests carry a ctest label
# (ctest -L LABEL); the sanitizer runs of CI pick theirs by label.
include(GoogleTest)

# The environment of the tests that render through Mesa (EGL surfaceless,
# llvmpipe): software rendering on any host, no shader cache (the test
# presets set both for every test as well). Mesa's driver leaves a few bytes
# allocated when eglTerminate unloads it; LeakSanitizer sees them in
# "<unknown module>", which no suppression can name, so the AddressSanitizer
# build checks these tests with leak detection off.
# NAVBOX_RENDER_TEST_ENVIRONMENT: for set_tests_properties();
# NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED: one variable, for
# gtest_discover_tests(PROPERTIES ENVIRONMENT), which splits a list.
set(NAVBOX_RENDER_TEST_ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;MESA_SHADER_CACHE_DISABLE=true")
set(NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED "LIBGL_ALWAYS_SOFTWARE=1")
if(NAVBOX_SANITIZE)
  set(NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED "ASAN_OPTIONS=abort_on_error=1:detect_leaks=0:strict_string_checks=1")
  list(APPEND NAVBOX_RENDER_TEST_ENVIRONMENT "${NAVBOX_RENDER_TEST_ENVIRONMENT_DISCOVERED}")
endif()

# navbox_label_directory(<folder> <label>...): the labels of every test of a
# folder and of its subfolders.
function(navbox_label_directory dir)
  set_property(DIRECTORY ${dir} PROPERTY LABELS ${ARGN})
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    navbox_label_directory(${subdir} ${ARGN})
  endforeach()
endfunction()

# navbox_test_room(<folder> <label>...): the folder's tests, labelled.
function(navbox_test_room dir)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    navbox_label_directory(${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${ARGN})
    navbox_collect_executables(${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${ARGN})
  endif()
endfunction()

navbox_test_room(unit unit)
navbox_test_room(unit/world unit)
navbox_test_room(unit/estimation unit)
navbox_test_room(unit/control unit)
navbox_test_room(unit/vehicle unit)
navbox_test_room(unit/executive unit executive)
navbox_test_room(unit/hal_linux unit)
navbox_test_room(unit/camera unit)
navbox_test_room(unit/stereo unit)
navbox_test_room(unit/board unit)
navbox_test_room(unit/vehicle_file unit)
navbox_test_room(unit/drivers unit)
navbox_test_room(unit/render unit)
navbox_test_room(plots tools)
navbox_test_room(bench bench)
navbox_test_room(sim scenario)
navbox_test_room(integration integration)
navbox_test_room(rt rt)
navbox_test_room(latency tools)
navbox_test_room(wcet tools)
navbox_test_room(layers layers)
navbox_test_room(cross cross)

# The UD filter's usage example (rt_core/math/examples): built and run.
add_subdirectory(${PROJECT_SOURCE_DIR}/rt_core/math/examples ${CMAKE_CURRENT_BINARY_DIR}/examples/ud)
navbox_label_directory(${PROJECT_SOURCE_DIR}/rt_core/math/examples unit)
navbox_collect_executables(${PROJECT_SOURCE_DIR}/rt_core/math/examples unit)

# navbox-tests-<label>: every executable of the label's folders.
foreach(label unit executive tools bench scenario integration rt layers cross)
  navbox_executables_target(navbox-tests-${label} ${label})
endforeach()
