// Exact propagation of the true state over an interval with the body rate
// and the specific force held constant (zero-order hold), in closed form.
//
// With φ = ω T, θ = |φ|, K = [φ]x and R(t) = R0 Exp(ω t):
//   q(T) = q0 ⊗ q(φ)
//   v(T) = v0 + T R0 Γ1 f + g T,           Γ1 = I + a1 K + a2 K²
//   p(T) = p0 + T v0 + T² R0 Γ2 f + ½ g T², Γ2 = ½ I + a2 K + a3 K²
//   a1 = (1 - cos θ)/θ², a2 = (θ - sin θ)/θ³, a3 = (θ²/2 + cos θ - 1)/θ⁴
// (Γ1 T = ∫₀ᵀ Exp(ω s) ds, Γ2 T² = ∫₀ᵀ∫₀ˢ Exp(ω u) du ds; Taylor series for
// small θ). Because the truth is produced by this map from the held signals,
// the truth is kinematically consistent with the noise-free IMU by
// construction, and any instant inside a tick (a camera trigger) is exact.
#pragma once

#include <cstdint>

#include "sim/world/truth_state.hpp"

namespace navbox::sim {

/// State at s0.t_ns + dt_ns reached with `held` applied over the interval.
/// The result carries `held` as its omega/f (the signals of the interval that
/// ended at it) and its acceleration at the end of the interval.
TruthState propagate_zoh(const TruthState& s0, const HeldImuSignals& held, std::int64_t dt_ns);

/// The true state at t_ns in [prev.t_ns, now.t_ns], where `now` was reached
/// from `prev` under the held signals that `now` carries.
TruthState truth_between(const TruthState& prev, const TruthState& now, std::int64_t t_ns);

}  // namespace navbox::sim
