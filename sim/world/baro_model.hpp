// Simulated barometric height (Paper 3 §5.1: "the IMU barometric sensor as
// height measurement plus AWGN"): height = true z of the body in N (N's origin
// is the take-off point, so that is the height above the initial datum) plus
// white noise, at rate_hz. A sample is taken at the first truth tick at or
// after each nominal sample time and stamped with that tick's time, so its
// value is exact for its stamp.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "sim/world/truth_state.hpp"
#include "sim/world/unit_normal.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

struct BaroOptions {
  double sigma_m = 0.3;
  double rate_hz = 25.0;
  std::int64_t first_sample_ns = 0;
};

class BaroModel {
 public:
  BaroModel(const BaroOptions& options, std::uint64_t seed);

  /// Call every truth tick; a sample when one is due.
  std::optional<estimation::BaroSample> update(const TruthState& truth);

  const BaroOptions& options() const { return options_; }

 private:
  BaroOptions options_;
  std::mt19937_64 rng_;
  UnitNormal normal_;
  std::uint64_t next_index_ = 0;
  std::int64_t next_due_ns_;
};

}  // namespace navbox::sim
