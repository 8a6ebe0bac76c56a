// The factor s(t) ∈ [1, 100] that scales the delta-pose noise of Paper 3
// §5.1 ("The standard deviation is varied over time by multiplication with a
// factor between 1 and 100 to simulate bad lighting conditions or missing
// environment features"; Fig. 13 top).
//
// s(t) is 1 most of the time, with smooth bumps: time is cut into slots of
// slot_s; a slot holds a bump with probability bump_probability; a bump lasts
// U[min_duration_s, max_duration_s] at a uniformly random position inside its
// slot, peaks at a log-uniform factor in [min_peak, max_peak], and is a raised
// cosine in log space: log s = log(peak) · ½ (1 - cos(2π u)), u ∈ [0, 1].
// Defaults: slot 30 s, probability 0.75 → one bump per 40 s on average.
// A pure function of (seed, t): any t can be queried in any order (plots).
#pragma once

#include <cstdint>

namespace navbox::sim {

struct VisionNoiseFactorOptions {
  double slot_s = 30.0;
  double bump_probability = 0.75;
  double min_duration_s = 5.0;
  double max_duration_s = 15.0;
  double min_peak = 10.0;
  double max_peak = 100.0;
  double start_s = 0.0;  ///< no bump before this time
};

class VisionNoiseFactor {
 public:
  explicit VisionNoiseFactor(std::uint64_t seed, const VisionNoiseFactorOptions& options = {})
      : seed_(seed), options_(options) {}

  double at(double t_s) const;
  double at_ns(std::int64_t t_ns) const { return at(static_cast<double>(t_ns) * 1e-9); }

  struct Bump {
    bool present;
    double start_s, duration_s, peak;
  };
  /// The bump of slot i (for tests and plots).
  Bump bump(std::int64_t slot) const;

  const VisionNoiseFactorOptions& options() const { return options_; }

 private:
  std::uint64_t seed_;
  VisionNoiseFactorOptions options_;
};

}  // namespace navbox::sim
