# Cross builds for the boards' ARM targets, run under qemu-user: the SGM
# matcher's NEON path against its scalar reference.
add_test(NAME cross.SgmNeonAgreesWithScalar
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sgm_neon.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cross.SgmNeonAgreesWithScalar PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
