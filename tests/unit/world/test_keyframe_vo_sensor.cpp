// Keyframe delta-pose sensor (Paper 3 §5.1) and its frame-to-frame mode (Paper 4 §4).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sim/world/camera_trigger.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/thesis_flight.hpp"
#include "rt_core/math/rotation.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::angle_between;

struct Collected {
  estimation::DeltaPose m;
  std::int64_t polled_at_ns;
};

// Fly the Paper 3 flight for `seconds` with a trigger and the VO sensor, polling every tick.
std::vector<Collected> run(const KeyframeVoOptions& vo_options, double seconds,
                           CameraTrigger& trigger, ThesisFlight& flight) {
  KeyframeVoSensor vo(vo_options, 77);
  std::vector<Collected> out;
  while (flight.time_s() < seconds) {
    flight.step();
    if (auto ev = trigger.update(flight.previous(), flight.state()))
      vo.on_trigger(*ev, trigger.last_truth());
    while (auto m = vo.poll(flight.state().t_ns)) out.push_back({*m, flight.state().t_ns});
  }
  return out;
}

// Independent computation of the camera delta from the trigger poses (matrices, not quaternions).
void expected_delta(const TruthState& b1, const TruthState& b2,
                    const estimation::CameraExtrinsics& e, Eigen::Vector3d& p_c1_c2,
                    Eigen::Matrix3d& c_c1_c2) {
  const Eigen::Matrix3d c_b_c = e.q_body_cam.toRotationMatrix();
  const Eigen::Matrix3d c_n_c1 = b1.q_nav_body.toRotationMatrix() * c_b_c;
  const Eigen::Matrix3d c_n_c2 = b2.q_nav_body.toRotationMatrix() * c_b_c;
  const Eigen::Vector3d p_n_c1 = b1.p_nav_body_m + b1.q_nav_body.toRotationMatrix() * e.p_body_cam;
  const Eigen::Vector3d p_n_c2 = b2.p_nav_body_m + b2.q_nav_body.toRotationMatrix() * e.p_body_cam;
  p_c1_c2 = c_n_c1.transpose() * (p_n_c2 - p_n_c1);
  c_c1_c2 = c_n_c1.transpose() * c_n_c2;
}

TEST(KeyframeVoSensor, DefaultCameraLooksForward) {
  const estimation::CameraExtrinsics e = default_camera_extrinsics();
  EXPECT_LT((e.q_body_cam * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((e.q_body_cam * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((e.q_body_cam * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_EQ(e.p_body_cam, Eigen::Vector3d(0.1, 0.0, 0.0));
}

TEST(KeyframeVoSensor, NoiseFreeDeltaEqualsTruthAndKeyframesHoldOneSecond) {
  ThesisFlight flight(3, test::kPaper3RateHz);
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 9.5});
  KeyframeVoOptions o;
  o.add_noise = false;
  o.delay_ns = 0;
  const std::vector<Collected> ms = run(o, 40.0, trigger, flight);  // includes the flip
  ASSERT_GT(ms.size(), 300U);
  std::uint64_t keyframe = 1;  // the first trigger is the first keyframe
  const double period_s = 1.0 / 9.5;
  int switches = 0;
  for (const Collected& c : ms) {
    const estimation::DeltaPose& m = c.m;
    const TruthState* b1 = trigger.truth_at(m.seq_start);
    const TruthState* b2 = trigger.truth_at(m.seq_end);
    ASSERT_NE(b1, nullptr);
    ASSERT_NE(b2, nullptr);
    Eigen::Vector3d p;
    Eigen::Matrix3d c12;
    expected_delta(*b1, *b2, o.extrinsics, p, c12);
    EXPECT_LT((m.p_c1_c2 - p).norm(), 1e-12);
    EXPECT_LT(angle_between(m.q_c1_c2, Eigen::Quaterniond(c12)), 1e-12);
    // Keyframe bookkeeping.
    EXPECT_EQ(m.seq_start, keyframe);
    ASSERT_EQ(m.keyframe_count, 1);
    const double span_s = static_cast<double>(b2->t_ns - b1->t_ns) * 1e-9;
    EXPECT_LT(span_s, 1.0 + period_s);
    if (span_s >= 1.0) {
      EXPECT_EQ(m.keyframes[0], m.seq_end);
      keyframe = m.seq_end;
      ++switches;
    } else {
      EXPECT_EQ(m.keyframes[0], m.seq_start);
    }
    EXPECT_EQ(m.line, 0U);
    // Declared covariance: the base σ times the factor at the trigger.
    EXPECT_GT(m.covariance(0, 0), 0.0);
  }
  EXPECT_NEAR(switches, 40.0 / (10.0 * period_s), 2.0);  // every 10th trigger at 9.5 Hz
}

TEST(KeyframeVoSensor, FrameToFrameMode) {
  ThesisFlight flight(3, test::kPaper3RateHz);
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 5.0});
  KeyframeVoOptions o = KeyframeVoOptions::paper4_table1();
  o.add_noise = false;
  const std::vector<Collected> ms = run(o, 20.0, trigger, flight);
  ASSERT_GT(ms.size(), 90U);
  for (const Collected& c : ms) {
    EXPECT_EQ(c.m.seq_start + 1, c.m.seq_end);
    EXPECT_EQ(c.m.keyframe_count, 1);
    EXPECT_EQ(c.m.keyframes[0], c.m.seq_end);
    EXPECT_NEAR(c.m.covariance(0, 0), 1e-6, 1e-18);
    EXPECT_NEAR(c.m.covariance(5, 5), std::pow(0.5 * std::numbers::pi / 180.0, 2), 1e-18);
  }
}

TEST(KeyframeVoSensor, DelayIsRespected) {
  for (const std::int64_t delay_ns : {std::int64_t{0}, std::int64_t{5'000'000},
                                      std::int64_t{100'000'000}, std::int64_t{600'000'000}}) {
    ThesisFlight flight(3, test::kPaper3RateHz);
    CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 9.5});
    KeyframeVoOptions o;
    o.delay_ns = delay_ns;
    const std::vector<Collected> ms = run(o, 10.0, trigger, flight);
    ASSERT_GT(ms.size(), 80U);
    for (const Collected& c : ms) {
      const std::int64_t release = trigger.truth_at(c.m.seq_end)->t_ns + delay_ns;
      EXPECT_GE(c.polled_at_ns, release);
      EXPECT_LT(c.polled_at_ns, release + flight.dt_ns());  // at the first tick after release
    }
  }
}

// Normalized squared error of the noisy deltas against the truth, with the
// declared covariance: mean ≈ 6 (χ² with 6 degrees of freedom). With the
// noise factor on, σ_att reaches 2 rad, where a rotation-vector error wraps at
// π; the attitude part is then checked only where σ_att ≤ 0.1 rad.
TEST(KeyframeVoSensor, NoiseMatchesDeclaredCovariance) {
  for (const bool factor : {false, true}) {
    KeyframeVoOptions o;
    o.noise_factor_enabled = factor;
    o.delay_ns = 0;
    KeyframeVoSensor vo(o, 2024);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    double nees_sum = 0.0;
    int nees_count = 0, count = 0, att_count = 0, scaled = 0;
    Eigen::Matrix<double, 6, 1> z2_sum = Eigen::Matrix<double, 6, 1>::Zero();
    std::vector<TruthState> poses(1);  // index = seq
    const int samples = 6000;
    for (int k = 1; k <= samples + 1; ++k) {
      TruthState b;
      b.t_ns = static_cast<std::int64_t>(k) * 100'000'000;  // 10 Hz, 600 s: crosses noise bumps
      b.p_nav_body_m = Eigen::Vector3d(n(rng), n(rng), n(rng));
      b.q_nav_body = math::quat_from_rotation_vector(Eigen::Vector3d(n(rng), n(rng), n(rng)));
      poses.push_back(b);
      vo.on_trigger(estimation::TriggerEvent{0, static_cast<std::uint64_t>(k), b.t_ns}, b);
      while (auto m = vo.poll(b.t_ns)) {
        Eigen::Vector3d p;
        Eigen::Matrix3d c12;
        expected_delta(poses[m->seq_start], poses[m->seq_end], o.extrinsics, p, c12);
        Eigen::Matrix<double, 6, 1> e;
        e.head<3>() = m->p_c1_c2 - p;
        // Left perturbation in C1: C̃ = Exp(n) C  →  n = Log(C̃ Cᵀ).
        e.tail<3>() = math::rotation_vector_from_quat(
            Eigen::Quaterniond(m->q_c1_c2 * Eigen::Quaterniond(c12).conjugate()));
        const double s = vo.noise_factor(b.t_ns);
        if (s > 1.0) ++scaled;
        EXPECT_NEAR(std::sqrt(m->covariance(0, 0)), 0.01 * s, 1e-12);
        EXPECT_NEAR(std::sqrt(m->covariance(5, 5)), 0.02 * s, 1e-12);
        EXPECT_EQ(m->covariance(0, 1), 0.0);
        const Eigen::Matrix<double, 6, 1> z = e.cwiseQuotient(m->covariance.diagonal().cwiseSqrt());
        z2_sum.head<3>() += z.head<3>().cwiseAbs2();
        ++count;
        if (std::sqrt(m->covariance(3, 3)) <= 0.1) {
          z2_sum.tail<3>() += z.tail<3>().cwiseAbs2();
          ++att_count;
          nees_sum += z.squaredNorm();
          ++nees_count;
        }
      }
    }
    ASSERT_EQ(count, samples);
    if (factor) {
      EXPECT_GT(scaled, samples / 10);
    }
    ASSERT_GT(nees_count, samples / 2);
    const double mean = nees_sum / nees_count;
    EXPECT_NEAR(mean, 6.0, 0.6) << "factor " << factor;   // the ±10 % acceptance
    EXPECT_NEAR(mean, 6.0, 0.25) << "factor " << factor;  // ≈ 4.5 σ of the sample mean
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(z2_sum(i) / count, 1.0, 0.1) << i;
    for (int i = 3; i < 6; ++i) EXPECT_NEAR(z2_sum(i) / att_count, 1.0, 0.1) << i;
  }
}

TEST(KeyframeVoSensor, FirstTriggerOnlySetsTheKeyframe) {
  KeyframeVoOptions o;
  o.delay_ns = 0;
  KeyframeVoSensor vo(o, 1);
  TruthState b;
  b.t_ns = 1000;
  vo.on_trigger(estimation::TriggerEvent{2, 1, b.t_ns}, b);
  EXPECT_FALSE(vo.poll(b.t_ns).has_value());
  EXPECT_EQ(vo.keyframe_seq(), 1U);
  b.t_ns = 2000;
  vo.on_trigger(estimation::TriggerEvent{2, 2, b.t_ns}, b);
  auto m = vo.poll(b.t_ns);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->line, 2U);
  EXPECT_EQ(m->seq_start, 1U);
  EXPECT_EQ(m->seq_end, 2U);
}

}  // namespace
}  // namespace navbox::sim
