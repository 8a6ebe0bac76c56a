#include <bit>

#include "companion/stereo/sgm/matching_cost.hpp"

namespace navbox::stereo {

void matching_cost_row_scalar(const std::uint64_t* left_census, const std::uint64_t* right_census,
                              int width_px, int disparities, std::uint8_t* cost) {
  for (int x = 0; x < width_px; ++x) {
    std::uint8_t* c = cost + static_cast<std::ptrdiff_t>(x) * disparities;
    for (int d = 0; d < disparities; ++d) {
      c[d] = x - d >= 0
                 ? static_cast<std::uint8_t>(std::popcount(left_census[x] ^ right_census[x - d]))
                 : kOutsideCost;
    }
  }
}

}  // namespace navbox::stereo
