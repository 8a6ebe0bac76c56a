// Reference filter of the reference generator (Paper 3 §4.5, Fig. 11): the
// asymptotic M-th order low-pass lambda^M / (s + lambda)^M on each axis, M > 3
// so that the acceleration is smooth. Implemented as the chain of M equal
// first-order lags
//   x_1' = lambda (u - x_1),  x_k' = lambda (x_{k-1} - x_k),  y = x_M,
// whose states give the output's derivatives exactly (0-based x[i] = x_{i+1}):
//   y^(n) = lambda^n sum_{i=0..n} (-1)^i C(n, i) x_{M-n+i},  n < M,
// e.g. y' = lambda (x_{M-1} - x_M), y'' = lambda^2 (x_{M-2} - 2 x_{M-1} + x_M).
//
// Each step is the exact solution for an input that moves linearly from the
// previous input to the new one over the step (the interpolation point moves
// at a constant speed within a control period). For u = u0 + r t the chain's
// forced solution is x_k = u - k r / lambda, and the rest e_k obeys the
// homogeneous chain, whose exact step (h = lambda dt) is
//   e_k <- exp(-h) sum_{j<=k} h^(k-j) / (k-j)! e_j.
// So the output is exactly the continuous filter's response to the
// piecewise-linear input: the impulse response is positive with unit area,
// hence |y'| <= max |u'| (the interpolation speed v_max bounds the reference
// velocity exactly), and |y''| <= max(impulse response) * (total variation of
// u').
//
// Changing lambda keeps y and its first M-1 derivatives (set_bandwidth), so a
// flight-mode switch causes no jump in position, velocity or acceleration.
// Header-only, fixed size, no allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace navbox::control {

/// The chain for any order >= 1 and dimension (the yaw filter uses order 2).
template <int Order, int Dim>
class LowpassChain {
  static_assert(Order >= 1, "a chain has at least one section");

 public:
  using Vec = Eigen::Matrix<double, Dim, 1>;
  using Mat = Eigen::Matrix<double, Dim, Dim>;

  /// bandwidth_radps > 0 and finite (the owner checks).
  explicit LowpassChain(double bandwidth_radps = 1.0) : lambda_(bandwidth_radps) {
    reset(Vec::Zero());
  }

  /// At rest at x: every state and the input at x, all derivatives zero.
  void reset(const Vec& x) {
    for (auto& s : x_) s = x;
    u_ = x;
  }

  /// New lambda with the same output and first Order-1 derivatives.
  void set_bandwidth(double bandwidth_radps) {
    if (bandwidth_radps == lambda_) return;
    std::array<Vec, Order> d;
    for (int n = 0; n < Order; ++n) d[std::size_t(n)] = derivative(n);
    lambda_ = bandwidth_radps;
    set_from_derivatives(d);
  }

  /// Advance by dt_s > 0 with the input moving linearly from input() to u_end.
  void step(const Vec& u_end, double dt_s) {
    const double h = lambda_ * dt_s;
    if (h != cached_h_) {  // fixed period and bandwidth: one exp per run
      cached_h_ = h;
      const double e = std::exp(-h);
      double c = 1.0;
      for (int n = 0; n < Order; ++n) {
        coefficient_[std::size_t(n)] = e * c;  // exp(-h) h^n / n!
        c *= h / double(n + 1);
      }
    }
    const Vec lag_per_section = (u_end - u_) / h;  // r / lambda
    std::array<Vec, Order> e;
    for (int k = 0; k < Order; ++k) {
      e[std::size_t(k)] = x_[std::size_t(k)] - (u_ - double(k + 1) * lag_per_section);
    }
    for (int k = 0; k < Order; ++k) {
      Vec sum = Vec::Zero();
      for (int j = 0; j <= k; ++j) sum += coefficient_[std::size_t(k - j)] * e[std::size_t(j)];
      x_[std::size_t(k)] = u_end - double(k + 1) * lag_per_section + sum;
    }
    u_ = u_end;
  }

  /// The input jumps to u (the next step starts from it).
  void set_input(const Vec& u) { u_ = u; }

  /// n-th derivative of the output, 0 <= n < Order.
  [[nodiscard]] Vec derivative(int n) const {
    Vec sum = Vec::Zero();
    double binomial = 1.0, sign = 1.0;
    for (int i = 0; i <= n; ++i) {
      sum += (sign * binomial) * x_[std::size_t(Order - 1 - n + i)];
      binomial = binomial * double(n - i) / double(i + 1);
      sign = -sign;
    }
    return std::pow(lambda_, n) * sum;
  }

  /// Chain states that reproduce the output derivatives d[0..Order-1].
  void set_from_derivatives(const std::array<Vec, Order>& d) {
    for (int n = 0; n < Order; ++n) {
      Vec rest = Vec::Zero();
      double binomial = double(n), sign = -1.0;  // i = 1 term: (-1)^1 C(n, 1)
      for (int i = 1; i <= n; ++i) {
        rest += (sign * binomial) * x_[std::size_t(Order - 1 - n + i)];
        binomial = binomial * double(n - i) / double(i + 1);
        sign = -sign;
      }
      x_[std::size_t(Order - 1 - n)] = d[std::size_t(n)] / std::pow(lambda_, n) - rest;
    }
  }

  /// Every state and the input mapped by x' = a x + b (all of them are points:
  /// the derivatives map with a alone).
  void transform(const Mat& a, const Vec& b) {
    for (auto& s : x_) s = a * s + b;
    u_ = a * u_ + b;
  }

  [[nodiscard]] Vec output() const { return x_[std::size_t(Order - 1)]; }
  [[nodiscard]] const Vec& input() const { return u_; }
  [[nodiscard]] const Vec& state(int i) const { return x_[std::size_t(i)]; }
  [[nodiscard]] double bandwidth_radps() const { return lambda_; }
  static constexpr int order() { return Order; }

 private:
  std::array<Vec, Order> x_{};
  Vec u_ = Vec::Zero();
  double lambda_;
  double cached_h_ = -1.0;
  std::array<double, Order> coefficient_{};
};

/// The position reference filter of Paper 3 (order M > 3, per axis in N).
template <int M>
class ReferenceLowpass {
  static_assert(M >= 4, "Paper 3 §4.5: M > 3 to obtain a smooth acceleration");

 public:
  using Chain = LowpassChain<M, 3>;

  explicit ReferenceLowpass(double bandwidth_radps = 1.0) : chain_(bandwidth_radps) {}

  void reset(const Eigen::Vector3d& p_nav_m) { chain_.reset(p_nav_m); }
  void set_bandwidth(double bandwidth_radps) { chain_.set_bandwidth(bandwidth_radps); }
  void step(const Eigen::Vector3d& u_end_nav_m, double dt_s) { chain_.step(u_end_nav_m, dt_s); }
  void set_input(const Eigen::Vector3d& u_nav_m) { chain_.set_input(u_nav_m); }
  /// Reference switch: x' = R^T (x - p_ref) for every state.
  void change_frame(const Eigen::Matrix3d& r_apply, const Eigen::Vector3d& p_ref_nav_m) {
    chain_.transform(r_apply.transpose(), -r_apply.transpose() * p_ref_nav_m);
  }

  [[nodiscard]] Eigen::Vector3d position_nav_m() const { return chain_.output(); }
  [[nodiscard]] Eigen::Vector3d velocity_nav_mps() const { return chain_.derivative(1); }
  [[nodiscard]] Eigen::Vector3d acceleration_nav_mps2() const { return chain_.derivative(2); }
  [[nodiscard]] Eigen::Vector3d jerk_nav_mps3() const { return chain_.derivative(3); }
  [[nodiscard]] const Eigen::Vector3d& input_nav_m() const { return chain_.input(); }
  [[nodiscard]] double bandwidth_radps() const { return chain_.bandwidth_radps(); }
  [[nodiscard]] const Chain& chain() const { return chain_; }
  static constexpr int order() { return M; }

 private:
  Chain chain_;
};

}  // namespace navbox::control
