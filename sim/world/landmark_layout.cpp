#include "sim/world/landmark_layout.hpp"

#include <numbers>
#include <random>

namespace navbox::sim {

LandmarkSet make_corner_landmarks(std::uint64_t seed, const LandmarkLayoutOptions& options) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> height(options.height_min_m, options.height_max_m);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  const double hx = 0.5 * options.area_x_m, hy = 0.5 * options.area_y_m;
  const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                                               Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)};
  LandmarkSet set{};
  for (std::size_t i = 0; i < set.size(); ++i) {
    set[i].id = static_cast<std::uint32_t>(i);
    set[i].p_nav_prf_m = Eigen::Vector3d(corners[i].x(), corners[i].y(), height(rng));
    set[i].q_nav_prf = Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()));
  }
  return set;
}

}  // namespace navbox::sim
