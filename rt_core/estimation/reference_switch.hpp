// Reference switching (Paper 4 §3.3, eqs. 19-20): every navigation-frame
// quantity is re-expressed in a new frame N' with origin p_ref and axes
// R_apply, where R_apply is the reference's estimated orientation, only its
// rotation about gravity (yaw), or the identity:
//   p' = R^T (p - p_ref),  v' = R^T v,  C' = R^T C,  g' = R^T g.
// The error of R_apply is (I + [J dsigma_ref]x) R_apply, which gives
//   dp' = R^T (dp - dp_ref + [p - p_ref]x J dsigma_ref)
//   dv' = R^T (dv + [v]x J dsigma_ref)
//   dsigma' = R^T (dsigma - J dsigma_ref).
// J = u d(yaw)/d(dsigma) for the full and the yaw-only rotation (u: up, the
// axis against gravity in the current frame): the new frame follows the
// reference's true yaw and keeps the tilt of R_apply as it is, exactly, so
// gravity in the new frame is known exactly and the tilt error stays with the
// reference (a kept landmark, the body pose). J = 0 for the identity. Eq. 20
// with J = I would make the frame's gravity an unmodelled estimate.
#pragma once

#include <cstdint>

#include "rt_core/estimation/direct_state.hpp"

namespace navbox::estimation {

/// The rotation of a switch (Paper 4 §3.3):
///  - kYawOnly: about gravity, so the new frame is gravity-aligned (the
///    thesis' choice for UAVs, the default everywhere).
///  - kFull: into the target's whole estimated orientation: its true yaw and
///    its estimated tilt, which is exact from then on (see J above).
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

/// The transform into a reference with pose (p_ref, q_ref) in the current
/// frame, whose gravity is g_nav (any length).
template <typename S>
SwitchTransform<S> switch_transform(const SlotPose<S>& ref, SwitchRotation rotation,
                                    const math::Vec3<S>& g_nav = -math::Vec3<S>::UnitZ()) {
  SwitchTransform<S> t;
  t.p_ref_nav_m = ref.p_nav_m;
  if (rotation == SwitchRotation::kIdentity) {
    t.r_apply.setIdentity();
    t.j_att.setZero();
    return t;
  }
  const math::Mat3<S> c = ref.q_nav.toRotationMatrix();
  // A: the axes of a gravity-aligned frame (z up) in the current one. In a
  // gravity-aligned current frame it is the identity, and the arithmetic below
  // is exactly that of a level frame.
  const bool level = g_nav.x() == S(0) && g_nav.y() == S(0) && g_nav.z() < S(0);
  const math::Mat3<S> a =
      level ? math::Mat3<S>::Identity()
            : math::Quat<S>::FromTwoVectors(math::Vec3<S>::UnitZ(), -g_nav).toRotationMatrix();
  const math::Mat3<S> cg = level ? c : math::Mat3<S>(a.transpose() * c);
  // d(yaw of cg)/d(dsigma), dsigma in the gravity-aligned axes.
  const S h2 = cg(0, 0) * cg(0, 0) + cg(1, 0) * cg(1, 0);
  math::Mat3<S> jg = math::Mat3<S>::Zero();
  jg(2, 0) = -cg(2, 0) * cg(0, 0) / h2;
  jg(2, 1) = -cg(2, 0) * cg(1, 0) / h2;
  jg(2, 2) = S(1);
  t.j_att = level ? jg : math::Mat3<S>(a * jg * a.transpose());
  if (rotation == SwitchRotation::kFull) {
    t.r_apply = c;
  } else {
    const math::Mat3<S> yaw = math::rotation_about_z<S>(math::yaw_of<S>(cg));
    t.r_apply = level ? yaw : math::Mat3<S>(a * yaw);
  }
  return t;
}

}  // namespace navbox::estimation
