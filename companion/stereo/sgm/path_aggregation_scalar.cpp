#include <algorithm>

#include "companion/stereo/sgm/path_aggregation.hpp"

namespace navbox::stereo {
namespace {
inline int saturate(int v) { return std::min(v, static_cast<int>(kPathCostGuard)); }
}  // namespace

int aggregate_step_scalar(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                          int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  const int jump = saturate(prev_min + p2);
  int cur_min = kPathCostGuard;
  for (int d = 0; d < disparities; ++d) {
    const int stay = prev[d];
    const int step = std::min(saturate(prev[d - 1] + p1), saturate(prev[d + 1] + p1));
    const int v = cost[d] + std::min(std::min(stay, step), jump) - prev_min;
    cur[d] = static_cast<std::int16_t>(v);
    cur_min = std::min(cur_min, v);
    sum[d] = static_cast<std::int16_t>(saturate(sum[d] + v));
  }
  return cur_min;
}

}  // namespace navbox::stereo
