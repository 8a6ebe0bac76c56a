// The kernels of one SIMD path, as a table the matcher picks once at
// construction. Stages without a kernel of their own in a path use the
// nearest one: AVX2 shares the SSE2 census; NEON uses the scalar census and
// winner-takes-all.
#pragma once

#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"
#include "companion/stereo/sgm/matching_cost.hpp"
#include "companion/stereo/sgm/path_aggregation.hpp"
#include "companion/stereo/sgm/simd_path.hpp"
#include "companion/stereo/sgm/winner_takes_all.hpp"

namespace navbox::stereo {

using CensusRowsFn = void (*)(const GreyImageView& img, int y0, int y1, std::uint64_t* census);

struct SgmKernels {
  SimdPath path = SimdPath::kScalar;
  CensusRowsFn census_rows = nullptr;
  MatchingCostRowFn matching_cost_row = nullptr;
  SweepRowFn sweep_row = nullptr;
  HorizontalPathsFn horizontal_paths = nullptr;
  SelectRowFn select_row = nullptr;
};

/// The kernels of a resolved, available path (kAuto is resolved first).
[[nodiscard]] SgmKernels sgm_kernels(SimdPath path);

}  // namespace navbox::stereo
