#include "hal/mock/vehicle/ground_contact.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "hal/mock/world/gravity.hpp"
#include "hal/mock/world/zoh_propagation.hpp"
#include "rt_core/math/rotation.hpp"

namespace navbox::sim {

GroundContact::GroundContact(const GroundContactOptions& options, std::int64_t dt_ns,
                             bool start_resting)
    : options_(options),
      dt_ns_(dt_ns),
      dt_s_(static_cast<double>(dt_ns) * 1e-9),
      phase_(start_resting ? ContactPhase::kResting : ContactPhase::kAirborne) {}

bool GroundContact::clearly_airborne(const TruthState& s) const {
  // The touchdown plan moves the body by at most a few |v|·dt + g·dt² (its
  // specific force is ~|v|/dt + g); 5× that plus 1 µm is far on the safe side.
  const double d = s.p_nav_body_m.z() - options_.height_m;
  return d > 5.0 * (s.v_nav_body_mps.norm() * dt_s_ + kGravity_mps2 * dt_s_ * dt_s_) + 1e-6;
}

bool GroundContact::touchdown_plan(const TruthState& s, HeldImuSignals* held,
                                   TruthState* s1) const {
  const double T = dt_s_;
  const Eigen::Matrix3d c = s.q_nav_body.toRotationMatrix();
  const Eigen::Quaterniond q_level(
      Eigen::AngleAxisd(std::atan2(c(1, 0), c(0, 0)), Eigen::Vector3d::UnitZ()));
  HeldImuSignals h;
  h.omega_body_radps =
      math::rotation_vector_from_quat(Eigen::Quaterniond(s.q_nav_body.conjugate() * q_level)) / T;

  // propagate_zoh is affine in f: its response from p = v = 0 gives the
  // columns of ∂p1/∂f and ∂v1/∂f without cancellation against p0.
  TruthState origin = s;
  origin.p_nav_body_m.setZero();
  origin.v_nav_body_mps.setZero();
  h.f_body_mps2.setZero();
  const TruthState base = propagate_zoh(origin, h, dt_ns_);
  Eigen::Matrix3d dp_df, dv_df;
  for (int j = 0; j < 3; ++j) {
    h.f_body_mps2 = Eigen::Vector3d::Unit(j);
    const TruthState r = propagate_zoh(origin, h, dt_ns_);
    dp_df.col(j) = r.p_nav_body_m - base.p_nav_body_m;
    dv_df.col(j) = r.v_nav_body_mps - base.v_nav_body_mps;
  }
  // Rows: v1_x = v0_x/2, v1_y = v0_y/2, p1_z + v1_z T/2 = height.
  Eigen::Matrix3d m;
  m.row(0) = dv_df.row(0);
  m.row(1) = dv_df.row(1);
  m.row(2) = dp_df.row(2) + 0.5 * T * dv_df.row(2);
  const Eigen::Vector3d& p0 = s.p_nav_body_m;
  const Eigen::Vector3d& v0 = s.v_nav_body_mps;
  const Eigen::Vector3d rhs(-0.5 * v0.x() - base.v_nav_body_mps.x(),
                            -0.5 * v0.y() - base.v_nav_body_mps.y(),
                            options_.height_m - p0.z() - T * v0.z() - base.p_nav_body_m.z() -
                                0.5 * T * (v0.z() + base.v_nav_body_mps.z()));
  h.f_body_mps2 = m.inverse() * rhs;
  *held = h;
  *s1 = propagate_zoh(s, h, dt_ns_);
  const double floor = options_.height_m - kTolerance_m;
  return h.f_body_mps2.allFinite() && p0.z() >= floor && s1->p_nav_body_m.z() >= floor;
}

TruthState GroundContact::begin_touchdown(const TruthState& s0) {
  HeldImuSignals held;
  TruthState s1;
  if (!touchdown_plan(s0, &held, &s1)) ++infeasible_touchdowns_;
  const double d0 = std::max(s0.p_nav_body_m.z() - options_.height_m, 0.0);
  const double vz = s0.v_nav_body_mps.z(), az = s0.a_nav_body_mps2.z();
  touchdown_speed_mps_ = std::sqrt(std::max(vz * vz - 2.0 * az * d0, 0.0));
  ++touchdowns_;
  phase_ = ContactPhase::kTouchdownStop;
  return s1;
}

TruthState GroundContact::advance(const TruthState& s0, const HeldImuSignals& free_flight) {
  const Eigen::Vector3d g = g_nav_mps2();
  switch (phase_) {
    case ContactPhase::kTouchdownStop: {
      // Tick 2: constant acceleration −v1/dt brings it to rest on the plane.
      const HeldImuSignals stop{Eigen::Vector3d::Zero(),
                                s0.q_nav_body.conjugate() * (-s0.v_nav_body_mps / dt_s_ - g)};
      phase_ = ContactPhase::kResting;
      return propagate_zoh(s0, stop, dt_ns_);
    }
    case ContactPhase::kResting: {
      if ((s0.q_nav_body * free_flight.f_body_mps2).z() <= kGravity_mps2) {
        const HeldImuSignals rest{Eigen::Vector3d::Zero(), s0.q_nav_body.conjugate() * (-g)};
        return propagate_zoh(s0, rest, dt_ns_);
      }
      phase_ = ContactPhase::kAirborne;
      ++lift_offs_;
      return propagate_zoh(s0, free_flight, dt_ns_);  // upward: clear of the plane
    }
    case ContactPhase::kAirborne:
      break;
  }
  TruthState s1 = propagate_zoh(s0, free_flight, dt_ns_);
  if (clearly_airborne(s1)) return s1;
  HeldImuSignals plan;
  TruthState s2;
  if (s1.p_nav_body_m.z() >= options_.height_m && touchdown_plan(s1, &plan, &s2)) return s1;
  return begin_touchdown(s0);
}

}  // namespace navbox::sim
