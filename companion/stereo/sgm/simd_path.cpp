#include "companion/stereo/sgm/simd_path.hpp"

namespace navbox::stereo {

std::string_view simd_path_name(SimdPath path) {
  switch (path) {
    case SimdPath::kAuto: return "auto";
    case SimdPath::kScalar: return "scalar";
    case SimdPath::kSse2: return "sse2";
    case SimdPath::kAvx2: return "avx2";
    case SimdPath::kNeon: return "neon";
  }
  return "?";
}

std::optional<SimdPath> parse_simd_path(std::string_view name) {
  for (SimdPath p : {SimdPath::kAuto, SimdPath::kScalar, SimdPath::kSse2, SimdPath::kAvx2,
                     SimdPath::kNeon}) {
    if (simd_path_name(p) == name) return p;
  }
  return std::nullopt;
}

bool simd_path_available(SimdPath path) {
  switch (path) {
    case SimdPath::kAuto:
    case SimdPath::kScalar:
      return true;
    case SimdPath::kSse2:
#if defined(__x86_64__) || defined(__SSE2__)
      return true;
#else
      return false;
#endif
    case SimdPath::kAvx2:
#if defined(__x86_64__)
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
#else
      return false;
#endif
    case SimdPath::kNeon:
#if defined(__ARM_NEON)
      return true;
#else
      return false;
#endif
  }
  return false;
}

SimdPath resolve_simd_path(SimdPath path) {
  if (path != SimdPath::kAuto) return path;
  for (SimdPath p : {SimdPath::kAvx2, SimdPath::kNeon, SimdPath::kSse2}) {
    if (simd_path_available(p)) return p;
  }
  return SimdPath::kScalar;
}

}  // namespace navbox::stereo
