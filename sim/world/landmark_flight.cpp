#include "sim/world/landmark_flight.hpp"

#include <cmath>
#include <numbers>

#include "sim/world/gravity.hpp"
#include "sim/world/seed_streams.hpp"

namespace navbox::sim {
namespace {

TruthState hovering_at(const Eigen::Vector3d& p_nav_m) {
  TruthState s;
  s.p_nav_body_m = p_nav_m;
  s.f_body_mps2 = Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
  return s;
}

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace

LandmarkFlight::LandmarkFlight(std::uint64_t seed, double imu_rate_hz,
                               const LandmarkFlightOptions& options)
    : options_(options),
      landmarks_(
          make_corner_landmarks(derive_seed(seed, SeedStream::kLandmarkLayout), options.layout)),
      quad_(imu_rate_hz,
            hovering_at(Eigen::Vector3d(
                0.0, 0.0, 0.5 * (options.layout.height_min_m + options.layout.height_max_m)))),
      tracker_(options.tracker),
      filter_(options.reference_bandwidth_radps),
      choice_rng_(derive_seed(seed, SeedStream::kLandmarkChoice)) {
  const Eigen::Vector3d& p0 = quad_.state().p_nav_body_m;
  carrot_.reset(0.0, PoseYaw(p0.x(), p0.y(), p0.z(), 0.0));
  filter_.reset(carrot_.at(0.0));
  fly_to(std::uniform_int_distribution<std::uint32_t>(0, 3)(choice_rng_), 0.0);
}

Eigen::Vector3d LandmarkFlight::hover_point_nav_m(std::uint32_t i) const {
  const Landmark& l = landmarks_[i];
  Eigen::Vector3d front = l.q_nav_prf * Eigen::Vector3d::UnitX();
  front.z() = 0.0;
  return l.p_nav_prf_m + options_.standoff_m * front.normalized();
}

double LandmarkFlight::hover_yaw_rad(std::uint32_t i) const {
  return std::remainder(yaw_of(landmarks_[i].q_nav_prf) + std::numbers::pi, 2.0 * std::numbers::pi);
}

void LandmarkFlight::fly_to(std::uint32_t target, double t_s) {
  target_ = target;
  target_point_nav_m_ = hover_point_nav_m(target);
  reached_ = false;
  carrot_.reset(t_s, carrot_.at(t_s));
  const PoseYaw goal(target_point_nav_m_.x(), target_point_nav_m_.y(), target_point_nav_m_.z(),
                     hover_yaw_rad(target));
  carrot_.add_segment(goal, options_.max_speed_mps, options_.max_yaw_rate_radps, true);
}

const TruthState& LandmarkFlight::step() {
  const double t = quad_.time_s();
  const double dt = quad_.dt_s();
  TrackingReference ref;
  ref.p_nav_m = filter_.position().head<3>();
  ref.v_nav_mps = filter_.velocity().head<3>();
  ref.a_nav_mps2 = filter_.acceleration().head<3>();
  ref.yaw_rad = filter_.position()(3);
  filter_.step(carrot_.at(t), dt);
  const TruthState& s = quad_.advance(tracker_.command(quad_.state(), ref, dt));

  const double t_now = quad_.time_s();
  if (!reached_) {
    if ((s.p_nav_body_m - target_point_nav_m_).squaredNorm() <=
        options_.reached_radius_m * options_.reached_radius_m) {
      reached_ = true;
      ++reached_count_;
      dwell_end_s_ = t_now + std::uniform_real_distribution<double>(
                                 options_.dwell_min_s, options_.dwell_max_s)(choice_rng_);
    }
  } else if (t_now >= dwell_end_s_) {
    // Uniform among the other three.
    const std::uint32_t step_ahead =
        std::uniform_int_distribution<std::uint32_t>(1, 3)(choice_rng_);
    fly_to((target_ + step_ahead) % 4U, t_now);
  }
  return s;
}

}  // namespace navbox::sim
