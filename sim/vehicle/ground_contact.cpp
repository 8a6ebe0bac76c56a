#include "sim/vehicle/ground_contact.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/zoh_propagation.hpp"

namespace navbox::sim {

double GroundContact::fastest_rate_per_s(const LandingGearOptions& g,
                                         const QuadrotorParameters& p) {
  const double n = kFeet, m = p.mass_kg, a2 = g.foot_offset_m * g.foot_offset_m;
  const double h2 = g.gear_height_m * g.gear_height_m;
  const double j_tilt = std::min(p.inertia_kgm2.x(), p.inertia_kgm2.y()),
               j_yaw = p.inertia_kgm2.z();
  const double k = g.stiffness_npm, c = g.damping_nspm;
  const double kt = g.tangential_stiffness_npm, ct = g.tangential_damping_nspm;
  // ω² and damping rates of each mode; rocking couples the horizontal
  // translation (feet below the centre of mass): the sum bounds its largest.
  const double w2 = std::max(
      {n * k / m, n * kt / m + n * (k * a2 + kt * h2) / j_tilt, n * kt * 2.0 * a2 / j_yaw});
  const double damping = std::max(
      {n * c / m, n * ct / m + n * (c * a2 + ct * h2) / j_tilt, n * ct * 2.0 * a2 / j_yaw});
  return std::max(std::sqrt(w2), damping);
}

bool GroundContact::valid_for(const GroundContactOptions& options,
                              const QuadrotorParameters& vehicle, std::int64_t dt_ns) {
  return options.valid() && vehicle.valid() && dt_ns > 0 &&
         fastest_rate_per_s(options.gear, vehicle) * static_cast<double>(dt_ns) * 1e-9 <=
             kMaxRateTimesDt;
}

LandingGearOptions GroundContact::fitted_gear(const LandingGearOptions& gear,
                                              const QuadrotorParameters& vehicle,
                                              std::int64_t dt_ns) {
  const double rate_dt = fastest_rate_per_s(gear, vehicle) * static_cast<double>(dt_ns) * 1e-9;
  if (!(rate_dt > kMaxRateTimesDt)) return gear;
  const double s = 0.999 * kMaxRateTimesDt / rate_dt;
  LandingGearOptions g = gear;
  g.stiffness_npm *= s * s;
  g.tangential_stiffness_npm *= s * s;
  g.damping_nspm *= s;
  g.tangential_damping_nspm *= s;
  return g;
}

GroundContact::GroundContact(const GroundContactOptions& options,
                             const QuadrotorParameters& vehicle, std::int64_t dt_ns,
                             const TruthState& initial)
    : options_(options),
      gear_(options.gear),
      mass_kg_(vehicle.mass_kg),
      inertia_kgm2_(vehicle.inertia_kgm2),
      dt_ns_(dt_ns),
      dt_s_(static_cast<double>(dt_ns) * 1e-9),
      static_compression_m_(vehicle.weight_n() / gear_.total_stiffness_npm()),
      plane_z_m_(options.height_m - options.gear.gear_height_m + static_compression_m_) {
  contact_ = contact_at(initial, Eigen::Vector3d::Zero(), anchors_);
  anchors_ = contact_.anchors;
  if (contact_.feet_in_contact == kFeet && initial.v_nav_body_mps.norm() < kRestSpeed_mps) {
    phase_ = ContactPhase::kResting;
  } else if (contact_.feet_in_contact > 0) {
    phase_ = ContactPhase::kContact;
  }
}

GearContact GroundContact::contact_at(const TruthState& s, const Eigen::Vector3d& omega_body_radps,
                                      const FootAnchors& anchors) const {
  const GearBodyState body{s.p_nav_body_m, s.v_nav_body_mps, s.q_nav_body, omega_body_radps};
  return gear_.evaluate(body, plane_z_m_, anchors);
}

TruthState GroundContact::advance(const TruthState& s0, const Eigen::Vector3d& omega0_body_radps,
                                  const Eigen::Vector3d& free_f_body_mps2,
                                  const Eigen::Vector3d& free_omega_dot_body_radps2,
                                  Eigen::Vector3d* omega1_body_radps) {
  const Eigen::Vector3d& omega0 = omega0_body_radps;
  // One tick under a ground wrench held over it; ω1 by explicit Euler.
  const auto tick = [&](const Eigen::Vector3d& force_n, const Eigen::Vector3d& torque_nm,
                        Eigen::Vector3d* omega1) {
    *omega1 =
        omega0 + dt_s_ * (free_omega_dot_body_radps2 + torque_nm.cwiseQuotient(inertia_kgm2_));
    const HeldImuSignals held{0.5 * (omega0 + *omega1), free_f_body_mps2 + force_n / mass_kg_};
    return propagate_zoh(s0, held, dt_ns_);
  };

  // 1. Predictor with the wrench at t0.
  const GearContact c0 = contact_at(s0, omega0, anchors_);
  Eigen::Vector3d omega1;
  TruthState s1 = tick(c0.force_body_n, c0.torque_body_nm, &omega1);
  const TruthState s1_predicted = s1;
  // 2. The wrench at the predicted end.
  const GearContact c1 = contact_at(s1, omega1, c0.anchors);
  if (c0.feet_in_contact == 0 && c1.feet_in_contact == 0) {
    held_force_body_n_.setZero();
    held_torque_body_nm_.setZero();
  } else {
    // 3. Corrector: the trapezoidal mean of the two.
    held_force_body_n_ = 0.5 * (c0.force_body_n + c1.force_body_n);
    held_torque_body_nm_ = 0.5 * (c0.torque_body_nm + c1.torque_body_nm);
    s1 = tick(held_force_body_n_, held_torque_body_nm_, &omega1);
  }
  // 4. Anchors (set, kept or dragged) and the phase at the end of the tick.
  contact_ = contact_at(s1, omega1, c0.anchors);
  anchors_ = contact_.anchors;
  update_phase(s0, s1_predicted, c0, c1, omega1, s1);
  *omega1_body_radps = omega1;
  return s1;
}

void GroundContact::update_phase(const TruthState& s0, const TruthState& s1_free,
                                 const GearContact& c0, const GearContact& c1,
                                 const Eigen::Vector3d& omega1, const TruthState& s1) {
  const int feet = contact_.feet_in_contact;
  if (phase_ == ContactPhase::kAirborne && feet > 0) {
    ++touchdowns_;
    // c0 has no foot down (airborne at t0), so s1_free (with c1) is the
    // free-flight end; the lowest foot crossed the plane at the fraction λ.
    const double above0 = -c0.max_penetration_m();
    const double above1 = -c1.max_penetration_m();
    const double lambda =
        above0 - above1 > 0.0 ? std::clamp(above0 / (above0 - above1), 0.0, 1.0) : 1.0;
    const double vz =
        s0.v_nav_body_mps.z() + lambda * (s1_free.v_nav_body_mps.z() - s0.v_nav_body_mps.z());
    touchdown_speed_mps_ = std::max(0.0, -vz);
    max_touchdown_speed_mps_ = std::max(max_touchdown_speed_mps_, touchdown_speed_mps_);
  } else if (phase_ != ContactPhase::kAirborne && feet == 0) {
    ++lift_offs_;
  }
  if (feet == 0) {
    phase_ = ContactPhase::kAirborne;
  } else if (feet == kFeet && s1.v_nav_body_mps.norm() < kRestSpeed_mps &&
             omega1.norm() < kRestRate_radps) {
    phase_ = ContactPhase::kResting;
  } else {
    phase_ = ContactPhase::kContact;
  }
}

}  // namespace navbox::sim
