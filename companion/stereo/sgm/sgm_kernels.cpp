#include "companion/stereo/sgm/sgm_kernels.hpp"

#include "companion/stereo/sgm/census_transform.hpp"

namespace navbox::stereo {

SgmKernels sgm_kernels(SimdPath path) {
  switch (resolve_simd_path(path)) {
    case SimdPath::kSse2:
      return {SimdPath::kSse2, census_rows_sse2, matching_cost_row_sse2, sweep_row_sse2, horizontal_paths_sse2,
              select_row_sse2};
#if defined(__x86_64__)
    case SimdPath::kAvx2:
      return {SimdPath::kAvx2, census_rows_sse2, matching_cost_row_avx2, sweep_row_avx2, horizontal_paths_avx2,
              select_row_avx2};
#endif
    case SimdPath::kNeon:
      return {SimdPath::kNeon, census_rows_scalar, matching_cost_row_neon, sweep_row_neon, horizontal_paths_neon,
              select_row_scalar};
    default:
      return {SimdPath::kScalar, census_rows_scalar, matching_cost_row_scalar, sweep_row_scalar,
              horizontal_paths_scalar,
              select_row_scalar};
  }
}

}  // namespace navbox::stereo
