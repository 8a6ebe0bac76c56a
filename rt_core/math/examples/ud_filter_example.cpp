// Usage example of the UD filter API (rt_core/math/ud_covariance.hpp): a
// one-axis constant-velocity filter, state x = [position, velocity].
// Built as navbox-example-ud; ctest runs it (UdFilterExample).
//
// The covariance only ever exists as its factors P = U D U^T. It changes in
// two ways: one generalized prediction, P+ = Phi P Phi^T + G Q G^T (Paper 4
// eqs. 5-9: a weighted Gram-Schmidt of Y = [Phi U, G], weights D and Q), and
// scalar Bierman updates, one measurement row at a time.
#include <cstdio>

#include "rt_core/math/ud_covariance.hpp"

namespace {

// Capacity (states) and noise columns are compile-time: the object holds all
// its storage and scratch, and no call allocates.
constexpr int kCapacity = 8;
constexpr int kMaxNoise = 4;
using Covariance = navbox::math::UdCovariance<double, kCapacity, kMaxNoise>;

void print_diagonal(const char* when, const Covariance& cov) {
  std::printf("%-22s size %d, var(p) %.6f m^2, var(v) %.6f (m/s)^2, cov(p, v) %.6f\n", when,
              cov.size(), cov.variance(0), cov.variance(1), cov.covariance(0, 1));
}

}  // namespace

int main() {
  // Static, as a filter's covariance is: at the LR-INS' capacity (99 states)
  // the storage and scratch take a few hundred kB, too much for a stack.
  static Covariance cov;

  // Start from given factors: U unit upper triangular, D >= 0. Their size is
  // the active size (2 of the 8 states the storage holds). set_factors
  // refuses a U that is not unit upper triangular or a negative D.
  Eigen::Matrix2d u;
  u << 1.0, 0.5,  //
      0.0, 1.0;
  const Eigen::Vector2d d(0.04, 0.01);
  if (!cov.set_factors(u, d)) return 1;
  print_diagonal("start (U, D given):", cov);

  // One generalized prediction over dt: fill the prediction's description
  // after reset(old size, new size, computed rows, noise columns), then
  // predict(). Here both rows are computed (no copies): x+ = Phi x + G w,
  // w an acceleration of variance q.
  const double dt = 0.1, q = 0.5;
  auto& pr = cov.prediction();
  if (!pr.reset(2, 2, 2, 1)) return 1;
  pr.phi(0, 0) = 1.0;
  pr.phi(0, 1) = dt;
  pr.phi(1, 1) = 1.0;
  pr.g(0, 0) = 0.5 * dt * dt;
  pr.g(1, 0) = dt;
  pr.q(0) = q;
  if (!cov.predict()) return 1;  // false: an invalid description, P unchanged
  print_diagonal("after the prediction:", cov);

  // A scalar Bierman update with a position measurement z = h x + v,
  // var(v) = r: innovation = z - h x at the current estimate; the error-state
  // estimate delta receives K * innovation. False (and nothing changes) if
  // the innovation variance is not positive and finite.
  const double h[2] = {1.0, 0.0};
  const double innovation = 0.05, r = 0.01;
  double delta[2] = {0.0, 0.0};
  if (!cov.scalar_update(h, innovation, r, delta)) return 1;
  print_diagonal("after the update:", cov);
  std::printf("correction: dp %.6f m, dv %.6f m/s\n", delta[0], delta[1]);

  // Read-outs: the factors themselves, and whether they form a valid P.
  std::printf("U(0, 1) %.6f, D %.6f %.6f, valid %s\n", cov.u(0, 1), cov.d(0), cov.d(1),
              cov.valid() ? "yes" : "no");
  return cov.valid() ? 0 : 1;
}
