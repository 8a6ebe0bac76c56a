#include "rt_core/app/static_alignment.hpp"

#include <cmath>

namespace navbox::app {

estimation::DirectState<double> level_state(const Eigen::Vector3d& f, const Eigen::Vector3d& omega) {
  // At rest f_body = C_bn (0, 0, +g): the accelerometer measures the reaction to gravity.
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::sqrt(f.y() * f.y() + f.z() * f.z()));
  estimation::DirectState<double> x;
  x.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  x.gyro_bias_radps = omega;
  return x;
}

hal::Status align_at_rest(drivers::ImuDriver& imu, hal::Clock& clock, double sample_rate_hz, StaticAlignment& out,
                          double duration_s) {
  const std::int64_t period_ns = std::int64_t(1e9 / sample_rate_hz);
  const int wanted = std::max(10, int(duration_s * sample_rate_hz));
  Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_f2 = Eigen::Vector3d::Zero(), sum_w = Eigen::Vector3d::Zero();
  int n = 0;
  std::int64_t t_ns = clock.now_ns();
  for (int k = 0; k < 2 * wanted && n < wanted; ++k) {
    t_ns += period_ns;
    (void)clock.sleep_until_ns(t_ns);
    estimation::ImuSample s;
    double pressure_mbar = 0.0;
    if (!imu.read_imu(t_ns, s, pressure_mbar)) continue;
    sum_f += s.f_body_mps2;
    sum_f2 += s.f_body_mps2.cwiseProduct(s.f_body_mps2);
    sum_w += s.omega_body_radps;
    out.t_ns = t_ns;
    ++n;
  }
  if (n < wanted / 2) return hal::Status::failure(hal::Errc::kMalformed, "too few valid IMU samples at rest");
  const Eigen::Vector3d mean_f = sum_f / n;
  const Eigen::Vector3d spread = (sum_f2 / n - mean_f.cwiseProduct(mean_f)).cwiseMax(0.0).cwiseSqrt();
  if (spread.maxCoeff() > 0.5 || std::abs(mean_f.norm() - 9.81) > 1.0) {
    return hal::Status::failure(hal::Errc::kMalformed, "the vehicle moved during the alignment");
  }
  out.x0 = level_state(mean_f, sum_w / n);
  out.samples = n;
  // Levelling error from the accelerometer noise and an unknown bias (0.2 mg
  // class part), gyro bias from the rate noise over the window.
  out.sigmas.pos_m = 0.0;
  out.sigmas.vel_mps = 0.01;
  out.sigmas.att_rad = 0.005;
  out.sigmas.accel_bias_mps2 = 0.02;
  out.sigmas.gyro_bias_radps = 2e-4;
  return hal::Status::success();
}

}  // namespace navbox::app
