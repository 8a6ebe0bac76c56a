// Random generalized predictions in the Local Reference filter's layout, for
// the UD covariance tests and benchmarks: 15 main states (p, v, attitude
// error, accel bias, gyro bias), then slots of 6 (position + attitude error of
// a clone or a potential reference frame) at 15 + 6k; a new slot enters at
// index 15, older slots shift towards the last index.
//
// A PredictionSpec is kept in double so that one draw can be applied to a
// float UD factor and to the double dense reference alike.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace navbox::test {

inline constexpr int kMain = 15;
inline constexpr int kSlot = 6;

/// Logical index of the first state of slot k (k = 0 is the newest).
inline int slot_index(int k) { return kMain + kSlot * k; }
inline int slot_count(int n) { return (n - kMain) / kSlot; }

using Rng = std::mt19937_64;

inline Eigen::MatrixXd randn(Rng& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline int uniform_int(Rng& rng, int lo, int hi) {  // [lo, hi]
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

/// Well-conditioned symmetric positive definite P with state scales spanning
/// two orders of magnitude and strong correlations.
inline Eigen::MatrixXd random_psd(Rng& rng, int n, int rank = -1) {
  if (rank < 0) rank = n;
  const Eigen::MatrixXd a = randn(rng, n, rank) / std::sqrt(double(std::max(rank, 1)));
  Eigen::MatrixXd p = a * a.transpose();
  if (rank == n) p += 0.05 * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) scale(i) = std::pow(10.0, uniform(rng, -1.0, 1.0));
  return scale.asDiagonal() * p * scale.asDiagonal();
}

/// Singular PSD P of the kinds a filter produces: `copies` states that
/// duplicate others (clones right after cloning) and `zeros` states of zero
/// variance, at random positions among n.
inline Eigen::MatrixXd random_singular_psd(Rng& rng, int n, int copies, int zeros) {
  const int m = n - copies - zeros;
  const Eigen::MatrixXd p0 = random_psd(rng, m);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, m);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (int i = 0; i < n; ++i) {
    const int row = order[std::size_t(i)];
    if (i < m)
      t(row, i) = 1.0;
    else if (i < m + copies)
      t(row, uniform_int(rng, 0, m - 1)) = 1.0;
  }
  return t * p0 * t.transpose();
}

/// Phi ~ 0.95 I + 0.05 N / sqrt(dim): contractive on average, so repeated
/// predictions keep P bounded.
inline Eigen::MatrixXd random_transition(Rng& rng, int dim = kMain) {
  return 0.95 * Eigen::MatrixXd::Identity(dim, dim) + 0.05 * randn(rng, dim, dim) / std::sqrt(dim);
}

/// Phi = I + dt F: the transition over a tiny time.
inline Eigen::MatrixXd tiny_transition(Rng& rng, double dt, int dim = kMain) {
  return Eigen::MatrixXd::Identity(dim, dim) + dt * randn(rng, dim, dim);
}

inline Eigen::VectorXd random_q(Rng& rng, int count, double scale) {
  Eigen::VectorXd q(count);
  for (int i = 0; i < count; ++i) q(i) = scale * uniform(rng, 0.1, 1.0);
  return q;
}

/// Selection of position (0..2) and attitude error (6..8) of the main state.
inline Eigen::MatrixXd pose_selection() {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(kSlot, kMain);
  for (int i = 0; i < 3; ++i) {
    s(i, i) = 1.0;
    s(3 + i, 6 + i) = 1.0;
  }
  return s;
}

struct PredictionSpec {
  int old_size = 0;
  int new_size = 0;
  Eigen::MatrixXd phi;  ///< computed rows x old_size
  Eigen::MatrixXd g;    ///< computed rows x noise count
  Eigen::VectorXd q;
  std::vector<int> copy_from;  ///< new_size - computed rows entries
  std::vector<int> peak_hint;  ///< old states the backend may move to its peak first

  [[nodiscard]] int computed() const { return int(phi.rows()); }
  [[nodiscard]] int noise() const { return int(q.size()); }
};

/// Writes the spec into a backend's GeneralizedPrediction (any scalar).
template <typename Prediction>
bool fill(const PredictionSpec& spec, Prediction& pr) {
  using S = typename decltype(pr.q)::Scalar;
  if (!pr.reset(spec.old_size, spec.new_size, spec.computed(), spec.noise())) return false;
  for (int i = 0; i < spec.computed(); ++i) {
    for (int s = 0; s < spec.old_size; ++s) pr.phi(i, s) = S(spec.phi(i, s));
    for (int k = 0; k < spec.noise(); ++k) pr.g(i, k) = S(spec.g(i, k));
  }
  for (int k = 0; k < spec.noise(); ++k) pr.q(k) = S(spec.q(k));
  for (std::size_t i = 0; i < spec.copy_from.size(); ++i) pr.copy_from[i] = spec.copy_from[i];
  pr.peak_hint_count = int(spec.peak_hint.size());
  for (std::size_t h = 0; h < spec.peak_hint.size(); ++h) pr.peak_hint[h] = spec.peak_hint[h];
  return true;
}

template <typename Cov>
bool apply(const PredictionSpec& spec, Cov& cov) {
  return fill(spec, cov.prediction()) && cov.predict();
}

/// Main rows x+ = Phi x + g w (Phi over old columns 0..14), slots copied.
inline PredictionSpec propagation(int n, const Eigen::MatrixXd& phi, const Eigen::MatrixXd& g,
                                  const Eigen::VectorXd& q) {
  PredictionSpec s;
  s.old_size = s.new_size = n;
  s.phi = Eigen::MatrixXd::Zero(kMain, n);
  s.phi.leftCols(kMain) = phi;
  s.g = g;
  s.q = q;
  for (int i = kMain; i < n; ++i) s.copy_from.push_back(i);
  return s;
}

inline PredictionSpec random_propagation(Rng& rng, int n, double noise_scale = 1e-2) {
  return propagation(n, random_transition(rng), randn(rng, kMain, kMain),
                     random_q(rng, kMain, noise_scale));
}

/// Clone in prediction: the main state goes through Phi2 * Phi1, the new
/// clone (inserted at 15) takes p and attitude of the main state after Phi1
/// (at the trigger). Joint noise [main at end; clone] = [[Phi2 G1, G2],
/// [S G1, 0]] diag(q1, q2); zero q1 gives a noise-free clone.
inline PredictionSpec clone_prediction(int n, const Eigen::MatrixXd& phi1,
                                       const Eigen::MatrixXd& phi2, const Eigen::MatrixXd& g1,
                                       const Eigen::VectorXd& q1, const Eigen::MatrixXd& g2,
                                       const Eigen::VectorXd& q2) {
  const Eigen::MatrixXd sel = pose_selection();
  const int n1 = int(q1.size()), n2 = int(q2.size());
  PredictionSpec s;
  s.old_size = n;
  s.new_size = n + kSlot;
  s.phi = Eigen::MatrixXd::Zero(kMain + kSlot, n);
  s.phi.topLeftCorner(kMain, kMain) = phi2 * phi1;
  s.phi.block(kMain, 0, kSlot, kMain) = sel * phi1;
  s.g = Eigen::MatrixXd::Zero(kMain + kSlot, n1 + n2);
  s.g.topLeftCorner(kMain, n1) = phi2 * g1;
  s.g.topRightCorner(kMain, n2) = g2;
  s.g.bottomLeftCorner(kSlot, n1) = sel * g1;
  s.q.resize(n1 + n2);
  s.q << q1, q2;
  for (int i = kMain; i < n; ++i) s.copy_from.push_back(i);
  return s;
}

inline PredictionSpec random_clone_prediction(Rng& rng, int n, double noise_scale = 1e-2) {
  return clone_prediction(n, random_transition(rng), random_transition(rng),
                          randn(rng, kMain, kMain), random_q(rng, kMain, noise_scale),
                          randn(rng, kMain, kMain), random_q(rng, kMain, noise_scale));
}

/// Removes slot k: its rows are not copied, nothing is computed.
inline PredictionSpec marginalization(int n, int k) {
  PredictionSpec s;
  s.old_size = n;
  s.new_size = n - kSlot;
  s.phi.resize(0, n);
  s.g.resize(0, 0);
  s.q.resize(0);
  for (int i = 0; i < n; ++i) {
    if (i < slot_index(k) || i >= slot_index(k) + kSlot) s.copy_from.push_back(i);
  }
  return s;
}

/// Potential reference frame: new slot = A (pose of slot `from`, or of the
/// main state if from < 0) + T v, v ~ N(0, diag(r)); main rows unchanged.
inline PredictionSpec prf_augmentation(Rng& rng, int n, int from, double noise_scale = 1e-2) {
  PredictionSpec s;
  s.old_size = n;
  s.new_size = n + kSlot;
  s.phi = Eigen::MatrixXd::Zero(kMain + kSlot, n);
  s.phi.topLeftCorner(kMain, kMain).setIdentity();
  const Eigen::MatrixXd a =
      Eigen::MatrixXd::Identity(kSlot, kSlot) + 0.3 * randn(rng, kSlot, kSlot);
  if (from < 0) {
    s.phi.block(kMain, 0, kSlot, kMain) = a * pose_selection();
  } else {
    s.phi.block(kMain, slot_index(from), kSlot, kSlot) = a;
  }
  s.g = Eigen::MatrixXd::Zero(kMain + kSlot, kSlot);
  s.g.bottomRows(kSlot) = randn(rng, kSlot, kSlot);
  s.q = random_q(rng, kSlot, noise_scale);
  for (int i = kMain; i < n; ++i) s.copy_from.push_back(i);
  return s;
}

/// Reference switch to slot `ref`, which leaves the state: every nav-frame
/// state (p, v, attitude, slots) becomes B x_i + C x_ref, biases stay, every
/// row is computed.
inline PredictionSpec reference_switch(Rng& rng, int n, int ref, double noise_scale = 1e-4) {
  const int r0 = slot_index(ref);
  PredictionSpec s;
  s.old_size = n;
  s.new_size = n - kSlot;
  s.phi = Eigen::MatrixXd::Zero(s.new_size, n);
  int row = 0;
  for (int i = 0; i < n; i += 3) {
    if (i == r0) {
      i += 3;  // both triples of the reference slot are skipped
      continue;
    }
    const bool bias = i >= 9 && i < kMain;
    s.phi.block(row, i, 3, 3) =
        Eigen::MatrixXd::Identity(3, 3) + (bias ? 0.0 : 0.1) * randn(rng, 3, 3);
    if (!bias) s.phi.block(row, r0, 3, kSlot) = 0.3 * randn(rng, 3, kSlot);
    row += 3;
  }
  s.g = Eigen::MatrixXd::Zero(s.new_size, kMain);
  s.g.topRows(kMain) = randn(rng, kMain, kMain);
  s.q = random_q(rng, kMain, noise_scale);
  for (int a = 0; a < kSlot; ++a) s.peak_hint.push_back(r0 + a);  // as LrIns does
  return s;
}

/// The spec with every number rounded to S: the inputs exactly as a backend
/// in S sees them, for a double reference of the very same problem.
template <typename S>
PredictionSpec rounded_to(PredictionSpec s) {
  s.phi = s.phi.template cast<S>().template cast<double>();
  s.g = s.g.template cast<S>().template cast<double>();
  s.q = s.q.template cast<S>().template cast<double>();
  return s;
}

/// Relative Frobenius distance of the covariances of two backends.
template <typename A, typename B>
double relative_error(const A& a, const B& b) {
  if (a.size() != b.size()) return INFINITY;
  const int n = a.size();
  Eigen::MatrixXd pa(n, n), pb(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      pa(i, j) = double(a.covariance(i, j));
      pb(i, j) = double(b.covariance(i, j));
    }
  }
  return (pa - pb).norm() / std::max(pb.norm(), 1e-300);
}

/// Exact copy [U | D] of a UD factor, to show that a refused operation changed
/// nothing.
template <typename Ud>
Eigen::MatrixXd snapshot(const Ud& ud) {
  const int n = ud.size();
  Eigen::MatrixXd s(n, n + 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) s(i, j) = double(ud.u(i, j));
    s(i, n) = double(ud.d(i));
  }
  return s;
}

/// Same size and bitwise the same entries.
inline bool identical(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

/// P of a backend, through its to_dense() read-out.
template <typename Cov>
Eigen::MatrixXd dense_of(const Cov& cov) {
  auto d = std::make_unique<typename Cov::Dense>();
  d->setZero();
  cov.to_dense(*d);
  return d->topLeftCorner(cov.size(), cov.size()).template cast<double>();
}

}  // namespace navbox::test
