// Landmark (PRF) observations of Paper 4 §4.1.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sim/world/camera_trigger.hpp"
#include "sim/world/landmark_flight.hpp"
#include "sim/world/prf_sensor.hpp"
#include "rt_core/math/rotation.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::angle_between;

std::vector<Landmark> two_landmarks() {
  Landmark a, b;
  a.id = 7;
  a.p_nav_prf_m = Eigen::Vector3d(0.0, 0.0, 1.5);
  a.q_nav_prf = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  b.id = 9;
  b.p_nav_prf_m = Eigen::Vector3d(10.0, 0.0, 1.5);
  b.q_nav_prf = Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()));
  return {a, b};
}

TEST(PrfSensor, OnlyWithinTwoMetresOfTheCamera) {
  PrfSensorOptions o;
  o.add_noise = false;
  const std::vector<Landmark> lm = two_landmarks();
  PrfSensor prf(o, lm, 1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int seen = 0, unseen = 0;
  for (std::uint64_t k = 1; k <= 2000; ++k) {
    TruthState b;
    b.t_ns = static_cast<std::int64_t>(k) * 200'000'000;
    b.p_nav_body_m = Eigen::Vector3d(u(rng), u(rng), 1.5 + u(rng) / 3.0);
    b.q_nav_body = math::quat_from_rotation_vector(
        Eigen::Vector3d(Eigen::Vector3d(u(rng), u(rng), u(rng)) / 3.0));
    const CameraPose cam = camera_pose(b, o.extrinsics);
    const double range = (lm[0].p_nav_prf_m - cam.p_nav_cam_m).norm();
    const int n = prf.on_trigger(estimation::TriggerEvent{1, k, b.t_ns}, b);
    EXPECT_EQ(n, range <= 2.0 ? 1 : 0) << range;
    (n ? seen : unseen) += 1;
    while (auto obs = prf.poll(b.t_ns)) {
      EXPECT_EQ(obs->landmark, 7U);
      EXPECT_EQ(obs->seq, k);
      EXPECT_EQ(obs->line, 1U);
      // Independent check with matrices: the observation puts the landmark back where it is.
      const Eigen::Matrix3d c_n_c = cam.q_nav_cam.toRotationMatrix();
      EXPECT_LT((cam.p_nav_cam_m + c_n_c * obs->p_cam_prf - lm[0].p_nav_prf_m).norm(), 1e-12);
      EXPECT_LT(angle_between(Eigen::Quaterniond(c_n_c * obs->q_cam_prf.toRotationMatrix()),
                              lm[0].q_nav_prf),
                1e-12);
      EXPECT_LE(obs->p_cam_prf.norm(), 2.0);
    }
  }
  EXPECT_GT(seen, 100);
  EXPECT_GT(unseen, 100);
}

TEST(PrfSensor, NoiseMatchesDeclaredCovariance) {
  PrfSensorOptions o;
  const std::vector<Landmark> lm = two_landmarks();
  PrfSensor prf(o, lm, 5);
  TruthState b;
  b.p_nav_body_m = Eigen::Vector3d(-1.0, 0.2, 1.4);
  b.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  const CameraPose cam = camera_pose(b, o.extrinsics);
  const Eigen::Vector3d p_true = cam.q_nav_cam.conjugate() * (lm[0].p_nav_prf_m - cam.p_nav_cam_m);
  const Eigen::Quaterniond q_true = cam.q_nav_cam.conjugate() * lm[0].q_nav_prf;
  double nees = 0.0;
  const int samples = 6000;
  for (int k = 1; k <= samples; ++k) {
    b.t_ns = k;
    ASSERT_EQ(prf.on_trigger(estimation::TriggerEvent{0, static_cast<std::uint64_t>(k), b.t_ns}, b),
              1);
    const auto obs = prf.poll(b.t_ns);
    ASSERT_TRUE(obs.has_value());
    EXPECT_NEAR(obs->covariance(0, 0), 4e-4, 1e-18);
    EXPECT_NEAR(obs->covariance(3, 3), std::pow(0.1 * std::numbers::pi / 180.0, 2), 1e-18);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = obs->p_cam_prf - p_true;
    e.tail<3>() =
        math::rotation_vector_from_quat(Eigen::Quaterniond(obs->q_cam_prf * q_true.conjugate()));
    nees += e.dot(obs->covariance.inverse() * e);
  }
  EXPECT_NEAR(nees / samples, 6.0, 0.25);
}

TEST(PrfSensor, DividerDelayAndFieldOfView) {
  PrfSensorOptions o;
  o.trigger_divider = 3;
  o.delay_ns = 250'000'000;
  o.add_noise = false;
  const std::vector<Landmark> lm = two_landmarks();
  PrfSensor prf(o, lm, 1);
  TruthState b;
  b.p_nav_body_m = Eigen::Vector3d(-1.0, 0.0, 1.5);  // landmark 1.1 m ahead of the camera
  for (std::uint64_t k = 1; k <= 9; ++k) {
    b.t_ns = static_cast<std::int64_t>(k) * 100'000'000;
    EXPECT_EQ(prf.on_trigger(estimation::TriggerEvent{0, k, b.t_ns}, b), k % 3 == 0 ? 1 : 0);
  }
  EXPECT_FALSE(prf.poll(549'999'999).has_value());
  auto first = prf.poll(550'000'000);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->seq, 3U);
  EXPECT_FALSE(prf.poll(550'000'000).has_value());
  EXPECT_EQ(prf.poll(2'000'000'000)->seq, 6U);
  EXPECT_EQ(prf.poll(2'000'000'000)->seq, 9U);

  // With a 60° half-angle field of view, a landmark behind the camera is not seen.
  o.trigger_divider = 1;
  o.max_off_axis_rad = 60.0 * std::numbers::pi / 180.0;
  PrfSensor fov(o, lm, 1);
  EXPECT_EQ(fov.on_trigger(estimation::TriggerEvent{0, 1, 0}, b), 1);
  b.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(fov.on_trigger(estimation::TriggerEvent{0, 2, 0}, b), 0);
}

TEST(PrfSensor, LandmarkFlightSeesItsTargetWhileDwelling) {
  LandmarkFlight flight(8, 180.0);
  CameraTrigger trigger(CameraTriggerOptions{.rate_hz = 5.0});
  PrfSensor prf(PrfSensorOptions{}, flight.landmarks(), 2);
  int dwelling_triggers = 0, dwelling_seen = 0, total = 0;
  const double duration_s = test::kOptimizedBuild ? 600.0 : 300.0;
  while (flight.time_s() < duration_s) {
    flight.step();
    if (auto ev = trigger.update(flight.previous(), flight.state())) {
      const int before = total;
      bool saw_target = false;
      total += prf.on_trigger(*ev, trigger.last_truth());
      while (auto obs = prf.poll(flight.state().t_ns)) {
        saw_target |= obs->landmark == flight.current_target_landmark();
        EXPECT_LE(obs->p_cam_prf.norm(), 2.0 + 0.2);  // noise
      }
      if (flight.at_target()) {
        ++dwelling_triggers;
        dwelling_seen += saw_target ? 1 : 0;
        EXPECT_GT(total, before);
      }
    }
  }
  const double triggers = 5.0 * duration_s;
  EXPECT_GT(dwelling_triggers, 0.1 * triggers);
  EXPECT_EQ(dwelling_seen, dwelling_triggers);
  // Observed on the approach too, but not everywhere.
  EXPECT_GT(total, 0.3 * triggers);
  EXPECT_LT(total, 1.0 * triggers);
}

}  // namespace
}  // namespace navbox::sim
