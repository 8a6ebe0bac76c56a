// Strapdown algorithm (Paper 3 eqs. 19-26): flat, non-rotating earth,
// orientation-vector attitude update, specific-force integration with the
// first-order rotation correction of eq. 26. One step per IMU sample; the
// sample is held constant over the step.
#pragma once

#include "rt_core/estimation/direct_state.hpp"

namespace navbox::estimation {

/// Bias-corrected IMU increment of one step, as the error model needs it.
template <typename S>
struct StrapdownIncrement {
  math::Vec3<S> omega_body_radps;  ///< bias-corrected angular rate
  math::Vec3<S> f_body_mps2;       ///< bias-corrected specific force
};

template <typename S>
StrapdownIncrement<S> corrected_increment(const DirectState<S>& x, const math::Vec3<S>& omega_radps,
                                          const math::Vec3<S>& f_mps2) {
  return {omega_radps - x.gyro_bias_radps, f_mps2 - x.accel_bias_mps2};
}

/// The acceleration in N that a specific-force sample means for state x:
/// C_nav_body (f - b_a) + g_nav (the position controller's measured x_dd, eq. 50).
template <typename S>
math::Vec3<S> measured_acceleration_nav(const DirectState<S>& x, const math::Vec3<S>& f_mps2,
                                        const math::Vec3<S>& g_nav) {
  return x.q_nav_body * (f_mps2 - x.accel_bias_mps2) + g_nav;
}

/// Advances x by dt_s with the bias-corrected increment (eqs. 24-26).
template <typename S>
void strapdown_step(DirectState<S>& x, const StrapdownIncrement<S>& inc, const math::Vec3<S>& g_nav,
                    S dt_s) {
  const math::Vec3<S> dsigma = inc.omega_body_radps * dt_s;                      // eq. 24
  const math::Mat3<S> c_nav_body = x.q_nav_body.toRotationMatrix();
  const math::Vec3<S> f_rot = inc.f_body_mps2 + S(0.5) * dsigma.cross(inc.f_body_mps2);
  const math::Vec3<S> dv = (c_nav_body * f_rot + g_nav) * dt_s;                 // eq. 26 (+ gravity)
  x.p_nav_body_m += (x.v_nav_body_mps + S(0.5) * dv) * dt_s;                    // eq. 19, trapezoid
  x.v_nav_body_mps += dv;
  x.q_nav_body = x.q_nav_body * math::quat_from_rotation_vector(dsigma);      // eq. 25
  x.q_nav_body.normalize();
}

}  // namespace navbox::estimation
