// The alpha-beta filter of the emergency descent (Paper 2 §2.2: "the
// vertical velocity is obtained by using an alpha-beta filter of the measured
// altitude"): a constant-velocity tracker of the raw altitude, with fixed
// gains.
//   predict(dt):  h += v dt                       (any number of times)
//   correct(z):   r = z - h;  h += alpha r;  v += (beta / T) r
// where T is the time predicted since the last correction: a missing sample
// is simply a longer prediction, and a filter predicted at the control rate
// (100 Hz) and corrected at the sensor rate is the filter of the sensor rate.
// NaN/Inf samples are ignored (counted); a negative, zero-length or
// non-finite prediction step is refused (counted).
//
// Gains (Kalata 1984, steady state of the Kalman filter of a white-
// acceleration target) from the tracking index lambda = sigma_a T^2 / sigma_n:
//   alpha = -(lambda^2 + 8 lambda - (lambda + 4) sqrt(lambda^2 + 8 lambda)) / 8
//   beta  =  (lambda^2 + 4 lambda - lambda sqrt(lambda^2 + 8 lambda)) / 4
// The defaults are those of a 25 Hz barometer (T = 0.04 s) with
// sigma_n = 0.3 m, for the small accelerations of an emergency descent,
// sigma_a = 1 m/s^2: lambda = 0.00533, alpha = 0.0981, beta = 0.00507. Their
// steady-state noise: sigma_h = 0.082 m, sigma_v = 0.088 m/s; a velocity step
// settles in about 1 s. Faster gains (sigma_a = 4 m/s^2: sigma_v = 0.2 m/s)
// let baro noise drive the descent controller; slower ones lag the
// response to a wrong hover thrust (emergency_descent.hpp).
#pragma once

#include <cmath>
#include <cstdint>

namespace navbox::control {

struct AlphaBetaGains {
  double alpha = 0.0981;
  double beta = 0.00507;
  /// Inside the stability triangle 0 < alpha < 2, 0 < beta < 4 - 2 alpha.
  [[nodiscard]] bool valid() const {
    return std::isfinite(alpha) && std::isfinite(beta) && alpha > 0.0 && alpha < 2.0 &&
           beta > 0.0 && beta < 4.0 - 2.0 * alpha;
  }
};

/// Kalata's steady-state gains for tracking index lambda (> 0).
[[nodiscard]] inline AlphaBetaGains alpha_beta_gains_from_tracking_index(double lambda) {
  if (!(std::isfinite(lambda) && lambda > 0.0)) return AlphaBetaGains{};
  const double r = std::sqrt(lambda * lambda + 8.0 * lambda);
  AlphaBetaGains g;
  g.alpha = -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * r) / 8.0;
  g.beta = (lambda * lambda + 4.0 * lambda - lambda * r) / 4.0;
  return g;
}

/// lambda = sigma_a T^2 / sigma_n for sensor period T and noise sigma_n.
[[nodiscard]] inline double tracking_index(double sigma_accel_mps2, double period_s,
                                           double sigma_noise_m) {
  return sigma_accel_mps2 * period_s * period_s / sigma_noise_m;
}

struct AlphaBetaCounters {
  std::uint64_t predictions = 0;
  std::uint64_t corrections = 0;
  std::uint64_t rejected_samples = 0;  ///< NaN/Inf altitude
  std::uint64_t rejected_steps = 0;    ///< dt <= 0 or not finite
  std::uint64_t rate_not_updated = 0;  ///< correction with no time predicted: altitude only
};

class AlphaBetaFilter {
 public:
  /// Invalid gains fall back to the defaults (gains_rejected() tells).
  explicit AlphaBetaFilter(const AlphaBetaGains& gains = {})
      : gains_(gains.valid() ? gains : AlphaBetaGains{}), gains_rejected_(!gains.valid()) {}

  /// No estimate: the next valid sample initializes the altitude (rate 0).
  void reset() {
    initialized_ = false;
    h_m_ = v_mps_ = since_correction_s_ = 0.0;
  }
  /// Seeds the estimate (a non-finite rate seeds 0); a non-finite altitude resets.
  void initialize(double h_m, double v_mps) {
    if (!std::isfinite(h_m)) {
      reset();
      return;
    }
    initialized_ = true;
    h_m_ = h_m;
    v_mps_ = std::isfinite(v_mps) ? v_mps : 0.0;
    since_correction_s_ = 0.0;
  }

  /// Constant-velocity prediction over dt_s (> 0); returns false if refused.
  bool predict(double dt_s) {
    if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
      ++counters_.rejected_steps;
      return false;
    }
    ++counters_.predictions;
    if (!initialized_) return true;
    h_m_ += v_mps_ * dt_s;
    since_correction_s_ += dt_s;
    return true;
  }

  /// One altitude sample; returns false if ignored (not finite).
  bool correct(double z_m) {
    if (!std::isfinite(z_m)) {
      ++counters_.rejected_samples;
      return false;
    }
    ++counters_.corrections;
    if (!initialized_) {
      initialize(z_m, 0.0);
      return true;
    }
    const double r = z_m - h_m_;
    h_m_ += gains_.alpha * r;
    if (since_correction_s_ > 1e-6) {
      v_mps_ += gains_.beta / since_correction_s_ * r;
    } else {
      ++counters_.rate_not_updated;
    }
    since_correction_s_ = 0.0;
    return true;
  }

  [[nodiscard]] bool initialized() const { return initialized_; }
  [[nodiscard]] double altitude_m() const { return h_m_; }
  [[nodiscard]] double vertical_velocity_mps() const { return v_mps_; }
  [[nodiscard]] double time_since_correction_s() const { return since_correction_s_; }
  [[nodiscard]] const AlphaBetaGains& gains() const { return gains_; }
  [[nodiscard]] bool gains_rejected() const { return gains_rejected_; }
  [[nodiscard]] const AlphaBetaCounters& counters() const { return counters_; }

 private:
  AlphaBetaGains gains_;
  bool gains_rejected_ = false;
  bool initialized_ = false;
  double h_m_ = 0.0;
  double v_mps_ = 0.0;
  double since_correction_s_ = 0.0;
  AlphaBetaCounters counters_;
};

}  // namespace navbox::control
