# Unit tests (GoogleTest). Added by tests/CMakeLists.txt; tests/unit/world has
# its own CMakeLists.txt, added there separately.

# navbox_unit_test(<name> <sources>...): a gtest executable linked with the
# RT core headers and gtest_main, its tests registered one by one in ctest.
function(navbox_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE navbox_rt_core GTest::gtest_main)
  if(COMMAND navbox_target_defaults)
    navbox_target_defaults(${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

navbox_unit_test(navbox-test-ud-covariance math/test_ud_covariance.cpp math/test_ud_prediction.cpp)
navbox_unit_test(navbox-test-vector-update math/test_vector_update.cpp)
navbox_unit_test(navbox-test-ud-no-alloc math/test_ud_no_alloc.cpp)
target_link_libraries(navbox-test-ud-no-alloc PRIVATE navbox_alloc_counter)
