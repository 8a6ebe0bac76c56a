// Fourth-order reference filter: a chain of four identical first-order lags
// with bandwidth w (transfer function w⁴/(s + w)⁴, critically damped, no
// overshoot). Its output and the derivatives read off the chain states,
//   x4, w(x3 - x4), w²(x2 - 2x3 + x4), w³(x1 - 3x2 + 3x3 - x4),
// are exact derivatives of one another in continuous time, so a tracker fed
// with (p, v, a) sees a consistent reference. Each step is the exact solution
// for an input held constant over the step. Header-only, fixed-size.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace navbox::sim {

template <int N>
class ReferenceFilter4 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit ReferenceFilter4(double bandwidth_radps = 2.0) : w_(bandwidth_radps) {
    reset(Vec::Zero());
  }

  /// At rest at x.
  void reset(const Vec& x) { x1_ = x2_ = x3_ = x4_ = x; }

  /// Chain states that reproduce the given output and derivatives.
  void set_state(const Vec& p, const Vec& v, const Vec& a, const Vec& j) {
    x4_ = p;
    x3_ = p + v / w_;
    x2_ = 2.0 * x3_ - x4_ + a / (w_ * w_);
    x1_ = 3.0 * x2_ - 3.0 * x3_ + x4_ + j / (w_ * w_ * w_);
  }

  /// Advance by dt_s with the input u held constant.
  void step(const Vec& u, double dt_s) {
    const double h = w_ * dt_s;
    if (dt_s != cached_dt_s_) {  // the tick is fixed: one exp per run, not per step
      cached_dt_s_ = dt_s;
      cached_decay_ = std::exp(-h);
    }
    const double e = cached_decay_;
    const double c2 = 0.5 * h * h, c3 = c2 * h / 3.0;
    const Vec e1 = x1_ - u, e2 = x2_ - u, e3 = x3_ - u, e4 = x4_ - u;
    x1_ = u + e * e1;
    x2_ = u + e * (e2 + h * e1);
    x3_ = u + e * (e3 + h * e2 + c2 * e1);
    x4_ = u + e * (e4 + h * e3 + c2 * e2 + c3 * e1);
  }

  Vec position() const { return x4_; }
  Vec velocity() const { return w_ * (x3_ - x4_); }
  Vec acceleration() const { return (w_ * w_) * (x2_ - 2.0 * x3_ + x4_); }
  Vec jerk() const { return (w_ * w_ * w_) * (x1_ - 3.0 * x2_ + 3.0 * x3_ - x4_); }
  double bandwidth_radps() const { return w_; }

 private:
  double w_;
  double cached_dt_s_ = -1.0, cached_decay_ = 0.0;
  Vec x1_, x2_, x3_, x4_;
};

}  // namespace navbox::sim
