// Placement of the Paper 4 §4.1 landmarks ("four distinct landmarks"): at
// the corners of an area_x_m × area_y_m rectangle centred on the origin of N,
// at a random height in [height_min_m, height_max_m], level, with a uniformly
// random yaw. Deterministic given the seed.
#pragma once

#include <array>
#include <cstdint>

#include "sim/world/landmark.hpp"

namespace navbox::sim {

struct LandmarkLayoutOptions {
  double area_x_m = 6.0;
  double area_y_m = 5.0;
  double height_min_m = 1.0;
  double height_max_m = 2.0;
};

using LandmarkSet = std::array<Landmark, 4>;

LandmarkSet make_corner_landmarks(std::uint64_t seed, const LandmarkLayoutOptions& options = {});

}  // namespace navbox::sim
