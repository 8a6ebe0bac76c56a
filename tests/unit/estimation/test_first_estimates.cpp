// First-estimate Jacobians (LrInsOptions::first_estimate_jacobians): a
// rotation of the whole state about gravity is unobservable (delta poses,
// gravity and height are invariant to it), so the filter must never gain
// information along it. With every Jacobian at its linearization point the
// direction N = [ez x p; ez x v; ez; 0; 0 | per slot ez x p_s; ez] satisfies
// H N = 0 and Phi N(prior) = N(next prior): the information N^T P^-1 N can only
// fall (process noise). The plain EKF gains some from its own corrections.
#include <gtest/gtest.h>

#include "tests/unit/estimation/filter_fixture.hpp"

namespace navbox::estimation::test {
namespace {

/// The yaw direction at the filter's linearization points.
Eigen::VectorXd yaw_direction(const UdFilter& f, bool first_estimates) {
  const Vec3 ez = Vec3::UnitZ();
  const int n = f.covariance().size();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  const Vec3 p = first_estimates ? f.prior_p_nav_m() : f.state().p_nav_body_m;
  const Vec3 vel = first_estimates ? f.prior_v_nav_mps() : f.state().v_nav_body_mps;
  v.segment<3>(kPos) = ez.cross(p);
  v.segment<3>(kVel) = ez.cross(vel);
  v.segment<3>(kAtt) = ez;
  for (int i = 0; i < f.slot_count(); ++i) {
    const int b = kMainSize + kSlotSize * i;
    const Vec3 ps = first_estimates ? f.slot(i).p_first_nav_m : f.slot(i).pose.p_nav_m;
    v.segment<3>(b + kSlotPos) = ez.cross(ps);
    v.segment<3>(b + kSlotAtt) = ez;
  }
  return v;
}

struct YawInformation {
  double first = 0.0, last = 0.0;
  double largest_gain = 0.0;  ///< largest rise between two cycles, relative
};

YawInformation fly(bool fej) {
  LrInsOptions opt = make_options(1, false);
  opt.first_estimate_jacobians = fej;
  opt.gravity_enabled = true;
  opt.gravity_every_cycles = 5;
  SimConfig sc;
  sc.imu_noise = true;
  sc.noise = opt.imu;
  sc.x0.v_nav_body_mps = Vec3(0.8, -0.5, 0.1);
  sc.x0.p_nav_body_m = Vec3(2.0, 1.0, 1.5);
  Sim sim(sc);
  InitialSigmas sig = test_sigmas();
  sig.pos_m = 0.05;  // P must be invertible
  auto f = make_filter<UdFilter>(opt);
  EXPECT_TRUE(f->initialize(sim.default_estimate(), sim.time_ns(), sig));
  DelayLine delays;
  KeyframeVo vo(0, kLine0, 60 * kMs, 5, 2, pose_covariance(0.01, 0.004), true);
  YawInformation out;
  double previous = 0.0;
  for (int k = 1; k <= 2000; ++k) {  // 10 s at 200 Hz, filter at 50 Hz
    const Sim::Tick tick = sim.tick();
    feed_tick(*f, tick);
    for (const auto& tr : tick.triggers) vo.on_trigger(sim, delays, tr);
    if (k % 10 == 0) delays.push(sim.time_ns(), sim.baro(0.05, true));
    for (const Input& in : delays.pop_due(sim.time_ns())) feed(*f, in);
    if (k % 4 != 0) continue;
    f->cycle();
    const Eigen::VectorXd nv = yaw_direction(*f, fej);
    const Eigen::MatrixXd p = dense_covariance(*f);
    const double info = nv.dot(p.ldlt().solve(nv));
    if (k == 4) out.first = info;
    if (previous > 0.0) out.largest_gain = std::max(out.largest_gain, info / previous - 1.0);
    previous = out.last = info;
  }
  EXPECT_GT(f->counters().delta_pose_updates, 80u);
  return out;
}

TEST(FirstEstimates, YawInformationNeverGrows) {
  const YawInformation fej = fly(true), plain = fly(false);
  std::printf("yaw information 1/rad^2: FEJ %.4g -> %.4g (largest rise %.2e), plain %.4g -> %.4g (%.2e)\n",
              fej.first, fej.last, fej.largest_gain, plain.first, plain.last, plain.largest_gain);
  EXPECT_LT(fej.largest_gain, 1e-5);  // ~1e-6: the strapdown is not exactly Phi's model
  EXPECT_LE(fej.last, fej.first);
  // The plain EKF gains yaw information it cannot have: the test can fail.
  EXPECT_GT(plain.largest_gain, 1e-3);
}

}  // namespace
}  // namespace navbox::estimation::test
