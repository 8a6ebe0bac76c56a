// Reference switching (Paper 4 §3.3, eqs. 19-20): every navigation-frame
// quantity is re-expressed in a new frame N' with origin p_ref and axes
// R_apply, where R_apply is the full reference orientation, only its rotation
// about gravity (yaw), or the identity:
//   p' = R^T (p - p_ref),  v' = R^T v,  C' = R^T C,  g' = R^T g.
// The error of R_apply is (I + [J dsigma_ref]x) R_apply with J = I (full),
// J = e_z d(yaw)/d(dsigma) (yaw-only) or J = 0 (identity), which gives
//   dp' = R^T (dp - dp_ref + [p - p_ref]x J dsigma_ref)
//   dv' = R^T (dv + [v]x J dsigma_ref)
//   dsigma' = R^T (dsigma - J dsigma_ref).
#pragma once

#include <cstdint>

#include "rt_core/estimation/direct_state.hpp"

namespace navbox::estimation {

/// The rotation of a switch (Paper 4 §3.3):
///  - kYawOnly: about gravity, so the new frame stays gravity-aligned (the
///    thesis' choice for UAVs, the default everywhere).
///  - kFull: into the target's whole orientation. Gravity in the new frame is
///    then the old one rotated by the target's estimated attitude, and the
///    filter has no state for its error: it takes it as exact, which makes the
///    attitude overconfident (navbox-sim lr24h --rotation full: attitude NEES
///    71 over 1 h, 0.99 if the sim hands the filter the true gravity). Use it
///    only where gravity does not matter.
///  - kIdentity: the old axes at the new origin; yaw is not re-referenced and
///    its uncertainty grows without bound.
enum class SwitchRotation : std::uint8_t { kFull, kYawOnly, kIdentity };

inline constexpr const char* rotation_name(SwitchRotation r) {
  return r == SwitchRotation::kFull ? "full" : r == SwitchRotation::kYawOnly ? "yaw" : "identity";
}

template <typename S>
struct SwitchTransform {
  math::Vec3<S> p_ref_nav_m = math::Vec3<S>::Zero();
  math::Mat3<S> r_apply = math::Mat3<S>::Identity();  ///< axes of N' in N
  math::Mat3<S> j_att = math::Mat3<S>::Identity();    ///< J above

  [[nodiscard]] math::Vec3<S> position(const math::Vec3<S>& p_nav) const {
    return r_apply.transpose() * (p_nav - p_ref_nav_m);
  }
  [[nodiscard]] math::Vec3<S> vector(const math::Vec3<S>& v_nav) const {
    return r_apply.transpose() * v_nav;
  }
  [[nodiscard]] math::Quat<S> orientation(const math::Quat<S>& q_nav_x) const {
    return (math::Quat<S>(r_apply.transpose()) * q_nav_x).normalized();
  }
};

/// The transform into a reference with pose (p_ref, q_ref) in the current frame.
template <typename S>
SwitchTransform<S> switch_transform(const SlotPose<S>& ref, SwitchRotation rotation) {
  SwitchTransform<S> t;
  t.p_ref_nav_m = ref.p_nav_m;
  const math::Mat3<S> c = ref.q_nav.toRotationMatrix();
  switch (rotation) {
    case SwitchRotation::kFull:
      t.r_apply = c;
      t.j_att.setIdentity();
      break;
    case SwitchRotation::kYawOnly: {
      t.r_apply = math::rotation_about_z<S>(math::yaw_of<S>(c));
      const S h2 = c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0);
      t.j_att.setZero();
      t.j_att(2, 0) = -c(2, 0) * c(0, 0) / h2;
      t.j_att(2, 1) = -c(2, 0) * c(1, 0) / h2;
      t.j_att(2, 2) = S(1);
      break;
    }
    case SwitchRotation::kIdentity:
      t.r_apply.setIdentity();
      t.j_att.setZero();
      break;
  }
  return t;
}

}  // namespace navbox::estimation
