// The instruction-set paths of the matcher's kernels, chosen at run time:
// AVX2 (own translation unit, -mavx2), SSE2 (the x86-64 baseline, as on the
// Core2Duo), NEON (ARM builds) and the scalar reference every path must agree
// with bit for bit.
#pragma once

#include <optional>
#include <string_view>

namespace navbox::stereo {

enum class SimdPath { kAuto, kScalar, kSse2, kAvx2, kNeon };

[[nodiscard]] std::string_view simd_path_name(SimdPath path);
[[nodiscard]] std::optional<SimdPath> parse_simd_path(std::string_view name);
/// Whether this build contains the path and this CPU runs it.
[[nodiscard]] bool simd_path_available(SimdPath path);
/// kAuto → the best available path; any other path unchanged.
[[nodiscard]] SimdPath resolve_simd_path(SimdPath path);

}  // namespace navbox::stereo
