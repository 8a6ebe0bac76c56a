#include "sim/render/depth_resampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace navbox::sim {

DepthResampling::DepthResampling(const DepthView& depth, const PinholeView& left_render, int source_stride_px,
                                 float near_m)
    : stride_(source_stride_px), near_m_(near_m) {
  const PinholeView& d = depth.view;
  samples_.resize(static_cast<std::size_t>(d.width_px) * static_cast<std::size_t>(d.height_px));
  std::size_t i = 0;
  for (int v = 0; v < d.height_px; ++v) {
    for (int u = 0; u < d.width_px; ++u, ++i) {
      const Eigen::Vector2d n = d.normalized({u, v});
      const Eigen::Vector3d ray_left = depth.R_depth_left.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
      const Eigen::Vector2d p = left_render.pixel(ray_left.head<2>() / ray_left.z());
      const double x0 = std::floor(p.x()), y0 = std::floor(p.y());
      if (x0 < 0.0 || y0 < 0.0 || x0 + 1.0 >= left_render.width_px || y0 + 1.0 >= left_render.height_px) {
        throw std::logic_error("depth view: a pixel falls outside the left render");
      }
      const auto ax = static_cast<float>(p.x() - x0), ay = static_cast<float>(p.y() - y0);
      const auto offset = static_cast<std::int32_t>(y0) * source_stride_px + static_cast<std::int32_t>(x0);
      // z along the ray (x, y, 1) of the left frame → z of the depth view.
      const double factor = (depth.R_depth_left * Eigen::Vector3d(ray_left / ray_left.z())).z();
      samples_[i] = {.offset = offset, .ax = ax, .ay = ay,
                     .nearest = offset + (ay >= 0.5F ? source_stride_px : 0) + (ax >= 0.5F ? 1 : 0),
                     .factor = static_cast<float>(factor)};
    }
  }
}

void DepthResampling::apply(const float* window_depth, float* out_z_m) const {
  const std::size_t n = samples_.size();
  const auto stride = static_cast<std::size_t>(stride_);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = samples_[i];
    const float* d = window_depth + s.offset;
    const float d00 = d[0], d01 = d[1], d10 = d[stride], d11 = d[stride + 1];
    const float largest = std::max(std::max(d00, d01), std::max(d10, d11));
    float w;  // window depth along the ray
    if (std::abs(d00 + d11 - d01 - d10) <= 1e-4F * largest && std::min(std::min(d00, d01), std::min(d10, d11)) > 0.0F) {
      const float top = d00 + s.ax * (d01 - d00), bottom = d10 + s.ax * (d11 - d10);
      w = top + s.ay * (bottom - top);
    } else {
      w = window_depth[s.nearest];
    }
    out_z_m[i] = s.factor * depth_z_m(w, near_m_);
  }
}

}  // namespace navbox::sim
