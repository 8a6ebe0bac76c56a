// Read-out and comparison helpers of the LR-INS tests: dense covariance,
// snapshots, covariance and state errors. Test code: allocates freely.
#pragma once

#include "tests/unit/estimation/filter_basics.hpp"

namespace navbox::estimation::test {

// ---------------------------------------------------------------------------
// Read-out and comparison.

template <typename F>
Eigen::MatrixXd dense_covariance(const F& f) {
  using S = typename F::Scalar;
  const int n = f.covariance().size();
  constexpr int kCapacity = F::Covariance::kCapacity;
  auto p = std::make_unique<Eigen::Matrix<S, kCapacity, kCapacity>>();
  p->setZero();
  f.covariance().to_dense(*p);
  return p->topLeftCorner(n, n).template cast<double>();
}

/// Everything observable of a filter, in double.
struct Snapshot {
  DirectState<double> x;
  Eigen::MatrixXd p;
  std::vector<Slot<double>> slots;
  std::size_t queued = 0;
  std::int64_t time_ns = 0;
  std::uint32_t frame_id = 0;
  Vec3 g_nav = Vec3::Zero();
  LrInsCounters counters;
};

template <typename F>
Snapshot snapshot(const F& f) {
  Snapshot s;
  const auto& x = f.state();
  s.x.p_nav_body_m = x.p_nav_body_m.template cast<double>();
  s.x.v_nav_body_mps = x.v_nav_body_mps.template cast<double>();
  s.x.q_nav_body = x.q_nav_body.template cast<double>();
  s.x.accel_bias_mps2 = x.accel_bias_mps2.template cast<double>();
  s.x.gyro_bias_radps = x.gyro_bias_radps.template cast<double>();
  s.p = dense_covariance(f);
  for (int i = 0; i < f.slot_count(); ++i) {
    const auto& sl = f.slot(i);
    Slot<double> d;
    d.kind = sl.kind;
    d.line = sl.line;
    d.seq = sl.seq;
    d.t_ns = sl.t_ns;
    d.landmark = sl.landmark;
    d.pose.p_nav_m = sl.pose.p_nav_m.template cast<double>();
    d.pose.q_nav = sl.pose.q_nav.template cast<double>();
    d.p_first_nav_m = sl.p_first_nav_m;
    s.slots.push_back(d);
  }
  s.queued = f.queued_measurements();
  s.time_ns = f.time_ns();
  s.frame_id = f.frame_id();
  s.g_nav = f.gravity_nav().template cast<double>();
  s.counters = f.counters();
  return s;
}

inline bool same_counters(const LrInsCounters& a, const LrInsCounters& b) {
  return a.predictions == b.predictions && a.clones_taken == b.clones_taken &&
         a.clones_marginalized == b.clones_marginalized && a.clones_evicted == b.clones_evicted &&
         a.prfs_augmented == b.prfs_augmented && a.prfs_dropped == b.prfs_dropped &&
         a.switches == b.switches && a.delta_pose_updates == b.delta_pose_updates &&
         a.prf_updates == b.prf_updates && a.reference_prf_updates == b.reference_prf_updates &&
         a.baro_updates == b.baro_updates &&
         a.gravity_updates == b.gravity_updates &&
         a.imu_steps_without_covariance == b.imu_steps_without_covariance;
}

/// Bitwise the same filter state (a refused input must change nothing).
inline void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.x.p_nav_body_m, b.x.p_nav_body_m);
  EXPECT_EQ(a.x.v_nav_body_mps, b.x.v_nav_body_mps);
  EXPECT_EQ(a.x.q_nav_body.coeffs(), b.x.q_nav_body.coeffs());
  EXPECT_EQ(a.x.accel_bias_mps2, b.x.accel_bias_mps2);
  EXPECT_EQ(a.x.gyro_bias_radps, b.x.gyro_bias_radps);
  ASSERT_EQ(a.p.rows(), b.p.rows());
  EXPECT_TRUE(a.p == b.p) << "covariance changed, max diff " << (a.p - b.p).cwiseAbs().maxCoeff();
  ASSERT_EQ(a.slots.size(), b.slots.size());
  for (std::size_t i = 0; i < a.slots.size(); ++i) {
    EXPECT_EQ(a.slots[i].kind, b.slots[i].kind);
    EXPECT_EQ(a.slots[i].line, b.slots[i].line);
    EXPECT_EQ(a.slots[i].seq, b.slots[i].seq);
    EXPECT_EQ(a.slots[i].landmark, b.slots[i].landmark);
    EXPECT_EQ(a.slots[i].pose.p_nav_m, b.slots[i].pose.p_nav_m);
    EXPECT_EQ(a.slots[i].pose.q_nav.coeffs(), b.slots[i].pose.q_nav.coeffs());
  }
  EXPECT_EQ(a.queued, b.queued);
  EXPECT_EQ(a.time_ns, b.time_ns);
  EXPECT_EQ(a.frame_id, b.frame_id);
  EXPECT_EQ(a.g_nav, b.g_nav);
  EXPECT_TRUE(same_counters(a.counters, b.counters));
}

/// `s` with its slots (and their covariance rows and columns) put in the order
/// of `like`'s slots, matched by kind, line, trigger id and landmark.
inline Snapshot reordered_like(const Snapshot& s, const Snapshot& like) {
  EXPECT_EQ(s.slots.size(), like.slots.size());
  if (s.slots.size() != like.slots.size()) return s;
  const int n = int(s.p.rows());
  std::vector<int> from(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < kMainSize; ++i) from[std::size_t(i)] = i;
  Snapshot out = s;
  for (std::size_t j = 0; j < like.slots.size(); ++j) {
    const auto& w = like.slots[j];
    std::size_t k = s.slots.size();
    for (std::size_t i = 0; i < s.slots.size(); ++i) {
      const auto& c = s.slots[i];
      if (c.kind == w.kind && c.line == w.line && c.seq == w.seq && c.landmark == w.landmark) k = i;
    }
    EXPECT_LT(k, s.slots.size()) << "slot " << w.line << "/" << w.seq << " missing";
    if (k == s.slots.size()) return s;
    out.slots[j] = s.slots[k];
    for (int a = 0; a < kSlotSize; ++a) {
      from[std::size_t(slot_index(int(j)) + a)] = slot_index(int(k)) + a;
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out.p(i, j) = s.p(from[std::size_t(i)], from[std::size_t(j)]);
  return out;
}

/// max_ij |a - b| / (sqrt(b_ii b_jj) + floor * max_k b_kk).
inline double covariance_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               double floor = 1e-12) {
  EXPECT_EQ(a.rows(), b.rows());
  if (a.rows() != b.rows()) return 1e300;
  const double scale = floor * b.diagonal().cwiseAbs().maxCoeff();
  double e = 0.0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j)
      e = std::max(e,
                   std::abs(a(i, j) - b(i, j)) / (std::sqrt(std::abs(b(i, i) * b(j, j))) + scale));
  return e;
}

/// State difference relative to (|value| + sigma) of the reference b, over the
/// direct state and every slot pose; attitude differences relative to sigma
/// plus 1 µrad: the frame's landmark has an exact yaw (sigma 0), where two
/// quaternions differ by their rounding (~1e-16 rad).
inline double state_error(const Snapshot& a, const Snapshot& b) {
  double e = 0.0;
  auto sigma = [&](int i) { return std::sqrt(std::max(b.p(i, i), 0.0)); };
  auto vec = [&](const Vec3& va, const Vec3& vb, int i0) {
    for (int k = 0; k < 3; ++k)
      e = std::max(e, std::abs(va(k) - vb(k)) / (std::abs(vb(k)) + sigma(i0 + k) + 1e-12));
  };
  auto att = [&](const Quat& qa, const Quat& qb, int i0) {
    const Vec3 d = attitude_difference(qa, qb);
    for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(d(k)) / (sigma(i0 + k) + 1e-6));
  };
  vec(a.x.p_nav_body_m, b.x.p_nav_body_m, kPos);
  vec(a.x.v_nav_body_mps, b.x.v_nav_body_mps, kVel);
  att(a.x.q_nav_body, b.x.q_nav_body, kAtt);
  vec(a.x.accel_bias_mps2, b.x.accel_bias_mps2, kAccBias);
  vec(a.x.gyro_bias_radps, b.x.gyro_bias_radps, kGyroBias);
  EXPECT_EQ(a.slots.size(), b.slots.size());
  for (std::size_t i = 0; i < std::min(a.slots.size(), b.slots.size()); ++i) {
    const int base = slot_index(int(i));
    vec(a.slots[i].pose.p_nav_m, b.slots[i].pose.p_nav_m, base + kSlotPos);
    att(a.slots[i].pose.q_nav, b.slots[i].pose.q_nav, base + kSlotAtt);
  }
  return e;
}

/// Error of the main pose/velocity w.r.t. the truth: [dp, dv, dsigma], true = est + err.
inline Eigen::Matrix<double, 9, 1> navigation_error(const DirectState<double>& truth,
                                                    const Snapshot& est) {
  Eigen::Matrix<double, 9, 1> e;
  e.segment<3>(0) = truth.p_nav_body_m - est.x.p_nav_body_m;
  e.segment<3>(3) = truth.v_nav_body_mps - est.x.v_nav_body_mps;
  e.segment<3>(6) = attitude_difference(truth.q_nav_body, est.x.q_nav_body);
  return e;
}

}  // namespace navbox::estimation::test
