#include "sim/vehicle/landing_gear.hpp"

#include <algorithm>
#include <cmath>

namespace navbox::sim {

bool LandingGearOptions::valid() const {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
  return pos(foot_offset_m) && pos(gear_height_m) && pos(stiffness_npm) && nonneg(damping_nspm) &&
         nonneg(friction_coefficient) && pos(tangential_stiffness_npm) &&
         nonneg(tangential_damping_nspm);
}

double GearContact::max_penetration_m() const {
  return *std::max_element(penetration_m.begin(), penetration_m.end());
}

Eigen::Vector3d LandingGear::foot_body_m(int i) const {
  // Same order and sides as the motors (motor_mixer.hpp).
  static constexpr std::array<double, kFeet> kX{+1.0, -1.0, -1.0, +1.0};
  static constexpr std::array<double, kFeet> kY{+1.0, +1.0, -1.0, -1.0};
  const auto k = static_cast<std::size_t>(i);
  return Eigen::Vector3d(kX[k] * options_.foot_offset_m, kY[k] * options_.foot_offset_m,
                         -options_.gear_height_m);
}

GearContact LandingGear::evaluate(const GearBodyState& body, double plane_z_m,
                                  const FootAnchors& anchors) const {
  const LandingGearOptions& o = options_;
  const Eigen::Matrix3d c = body.q_nav_body.toRotationMatrix();
  GearContact out;
  out.anchors = anchors;
  Eigen::Vector3d force_nav = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body = Eigen::Vector3d::Zero();
  for (int i = 0; i < kFeet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d r = foot_body_m(i);
    const Eigen::Vector3d p = body.p_nav_m + c * r;
    const Eigen::Vector3d v = body.v_nav_mps + c * body.omega_body_radps.cross(r);
    const double delta = plane_z_m - p.z();
    out.penetration_m[k] = delta;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (delta > 0.0) {
      ++out.feet_in_contact;
      if (!out.anchors.set[k]) {
        out.anchors.xy_nav_m[k] = p.head<2>();
        out.anchors.set[k] = true;
      }
      const double normal = std::max(0.0, o.stiffness_npm * delta - o.damping_nspm * v.z());
      Eigen::Vector2d tangential =
          -o.tangential_stiffness_npm * (p.head<2>() - out.anchors.xy_nav_m[k]) -
          o.tangential_damping_nspm * v.head<2>();
      const double cap = o.friction_coefficient * normal;
      const double magnitude = tangential.norm();
      if (magnitude > cap) {
        // Sliding: μ F_n along the stick force; the anchor follows the foot.
        tangential *= cap / magnitude;  // magnitude > cap >= 0
        out.anchors.xy_nav_m[k] = p.head<2>() + tangential / o.tangential_stiffness_npm;
      }
      f << tangential, normal;
    } else {
      out.anchors.set[k] = false;
    }
    out.foot_force_nav_n[k] = f;
    force_nav += f;
    torque_body += r.cross(c.transpose() * f);
  }
  out.force_body_n = c.transpose() * force_nav;
  out.torque_body_nm = torque_body;
  return out;
}

}  // namespace navbox::sim
