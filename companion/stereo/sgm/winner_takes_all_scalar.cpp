#include "companion/stereo/sgm/winner_takes_all.hpp"

namespace navbox::stereo {

void select_row_scalar(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                       std::int16_t* disparity_x16, std::int16_t* right_cost,
                       std::int16_t* right_disparity) {
  const auto min_of = [disparities](const std::int16_t* s) {
    int m = kSumGuard;
    for (int d = 0; d < disparities; ++d) m = std::min(m, static_cast<int>(s[d]));
    return m;
  };
  for (int x = 0; x < width_px; ++x) {
    std::int16_t* s = sums + x * disparities;
    int d_best = 0;
    for (int d = 1; d < disparities; ++d) {
      if (s[d] < s[d_best]) d_best = d;
    }
    const int best = s[d_best];
    const int second = least_cost_apart(s, disparities, d_best, min_of);
    disparity_x16[x] = winner_disparity_x16(s, x, disparities, d_best, best, second, rules);
    for (int d = 0; d < disparities; ++d) {
      if (s[d] < right_cost[x - d]) {
        right_cost[x - d] = s[d];
        right_disparity[x - d] = static_cast<std::int16_t>(d);
      }
    }
  }
}

}  // namespace navbox::stereo
