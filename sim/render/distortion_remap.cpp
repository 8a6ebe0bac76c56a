#include "sim/render/distortion_remap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace navbox::sim {

DistortionRemap::DistortionRemap(const CameraModel& camera, const PinholeView& render, int source_stride_px,
                                 int source_x_px)
    : source_stride_px_(source_stride_px) {
  samples_.resize(static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px));
  std::size_t i = 0;
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u, ++i) {
      const Eigen::Vector2d p = render.pixel(camera.unproject({u, v}));
      const double x0 = std::floor(p.x()), y0 = std::floor(p.y());
      if (x0 < 0.0 || y0 < 0.0 || x0 + 1.0 >= render.width_px || y0 + 1.0 >= render.height_px) {
        throw std::logic_error("distortion map: a camera pixel falls outside its render");
      }
      const auto ax = static_cast<int>(std::lround((p.x() - x0) * 16.0));  // 16 × 16 = 256
      const auto ay = static_cast<int>(std::lround((p.y() - y0) * 16.0));
      Sample& s = samples_[i];
      s.offset = static_cast<std::int32_t>(y0) * source_stride_px + source_x_px + static_cast<std::int32_t>(x0);
      s.weight[0] = static_cast<std::uint16_t>((16 - ax) * (16 - ay));
      s.weight[1] = static_cast<std::uint16_t>(ax * (16 - ay));
      s.weight[2] = static_cast<std::uint16_t>((16 - ax) * ay);
      s.weight[3] = static_cast<std::uint16_t>(ax * ay);
    }
  }
}

void DistortionRemap::apply(const std::uint8_t* source, std::uint8_t* out) const {
  const std::size_t stride = static_cast<std::size_t>(source_stride_px_);
  const std::size_t n = samples_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = samples_[i];
    const std::uint8_t* p = source + s.offset;
    const unsigned sum = s.weight[0] * p[0] + s.weight[1] * p[1] + s.weight[2] * p[stride] + s.weight[3] * p[stride + 1];
    out[i] = static_cast<std::uint8_t>((sum + 128U) >> 8U);
  }
}

}  // namespace navbox::sim
