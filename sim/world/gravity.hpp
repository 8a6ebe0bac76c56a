// Gravity of the simulated world. The navigation frame N is z-up (x, y
// horizontal, origin at the take-off point), so gravity points along -z.
// The one place that number lives for the simulation: truth generation, the
// IMU model and the tests all read it from here.
#pragma once

#include <Eigen/Core>

namespace navbox::sim {

/// Magnitude of gravity used by the simulated world [m/s^2].
inline constexpr double kGravity_mps2 = 9.81;

/// Gravity in the navigation frame, g_nav = (0, 0, -9.81) m/s^2.
inline Eigen::Vector3d g_nav_mps2() { return Eigen::Vector3d(0.0, 0.0, -kGravity_mps2); }

}  // namespace navbox::sim
