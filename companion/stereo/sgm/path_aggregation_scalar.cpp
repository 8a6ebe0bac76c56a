#include <algorithm>

#include "companion/stereo/sgm/path_aggregation_rows.hpp"

namespace navbox::stereo {
namespace {

struct ScalarKernel {
  template <int N>
  static void step(const std::uint8_t* const prev[N], const int prev_min[N], const int p2[N],
                   const std::uint8_t* cost, int p1, int disparities, std::uint8_t* const cur[N], int cur_min[N],
                   std::int16_t* sum, bool first_write) {
    const auto sat = [](int v) { return std::min(v, 255); };
    for (int k = 0; k < N; ++k) cur_min[k] = 255;
    for (int d = 0; d < disparities; ++d) {
      int total = first_write ? 0 : sum[d];
      for (int k = 0; k < N; ++k) {
        const std::uint8_t* q = prev[k];
        const int m = std::min({static_cast<int>(q[d]), sat(q[d - 1] + p1), sat(q[d + 1] + p1),
                                sat(prev_min[k] + p2[k])});
        const int v = cost[d] + m - prev_min[k];
        cur[k][d] = static_cast<std::uint8_t>(v);
        cur_min[k] = std::min(cur_min[k], v);
        total += v;
      }
      sum[d] = static_cast<std::int16_t>(total);
    }
  }
};

}  // namespace

void sweep_row_scalar(const SweepRow& row, const PathRowParams& params) {
  path_rows::sweep_row<ScalarKernel>(row, params);
}
void horizontal_paths_scalar(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                             std::int16_t* sum, const PathRowParams& params) {
  path_rows::horizontal_paths<ScalarKernel>(cost, image, scratch, sum, params);
}

}  // namespace navbox::stereo
