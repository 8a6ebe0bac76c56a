#include "sim/render/depth_resampling.hpp"

#include <cmath>
#include <stdexcept>

namespace navbox::sim {

DepthResampling::DepthResampling(const DepthView& depth, const PinholeView& left_render, int source_stride_px,
                                 float near_m)
    : near_m_(near_m) {
  const PinholeView& d = depth.view;
  samples_.resize(static_cast<std::size_t>(d.width_px) * static_cast<std::size_t>(d.height_px));
  std::size_t i = 0;
  for (int v = 0; v < d.height_px; ++v) {
    for (int u = 0; u < d.width_px; ++u, ++i) {
      const Eigen::Vector2d n = d.normalized({u, v});
      const Eigen::Vector3d ray_left = depth.R_depth_left.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
      const Eigen::Vector2d p = left_render.pixel(ray_left.head<2>() / ray_left.z());
      const double x = std::round(p.x()), y = std::round(p.y());
      if (x < 0.0 || y < 0.0 || x >= left_render.width_px || y >= left_render.height_px) {
        throw std::logic_error("depth view: a pixel falls outside the left render");
      }
      // The render pixel's own ray (z = 1 in the left frame), seen from the depth view.
      const Eigen::Vector2d m = left_render.normalized({x, y});
      const double factor = (depth.R_depth_left * Eigen::Vector3d(m.x(), m.y(), 1.0)).z();
      samples_[i] = {.offset = static_cast<std::int32_t>(y) * source_stride_px + static_cast<std::int32_t>(x),
                     .factor = static_cast<float>(factor)};
    }
  }
}

void DepthResampling::apply(const float* window_depth, float* out_z_m) const {
  const std::size_t n = samples_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = samples_[i];
    out_z_m[i] = s.factor * depth_z_m(window_depth[s.offset], near_m_);
  }
}

}  // namespace navbox::sim
