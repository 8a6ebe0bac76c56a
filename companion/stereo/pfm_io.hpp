// Portable Float Map, as the Middlebury stereo benchmark writes it: "Pf"
// (one channel), "width height", a scale whose sign gives the byte order
// (negative: little-endian), then float rows from the bottom row to the top.
// Invalid disparities are +infinity.
#pragma once

#include <string>
#include <vector>

namespace navbox::stereo {

struct FloatImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> pixels;  // top row first, row stride = width_px
};

/// Empty on success, else what went wrong.
[[nodiscard]] std::string write_pfm(const std::string& path, const FloatImage& image);
[[nodiscard]] std::string read_pfm(const std::string& path, FloatImage& image);

}  // namespace navbox::stereo
