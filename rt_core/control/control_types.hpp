// The contract between the control thread's pieces (Paper 3 §4.5, Paper 2
// §2.2): what the position controller reads from the fusion, what the
// reference generator hands it, and what goes to the autopilot.
//
// Frames: N navigation (z up, gravity (0, 0, -g)), B body. Attitude
// convention of the autopilot (drivers/autopilot_can/PROTOCOL.md): Z-Y-X Euler
// angles, C_nav_body = Rz(yaw) Ry(pitch) Rx(roll). With z up, a positive pitch
// tilts the thrust (body z) toward +x of the yaw frame, a positive roll toward
// -y of the yaw frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace navbox::control {

inline constexpr double kGravity_mps2 = 9.81;

/// The vehicle as the controller models it (m x_dd = f + h, eq. 50).
struct VehicleParameters {
  double mass_kg = 1.7;           ///< Pelican-class quadrotor with the navigation box
  double max_thrust_n = 2.0 * 1.7 * kGravity_mps2;  ///< full collective thrust (fraction 1)
  [[nodiscard]] double hover_fraction() const { return mass_kg * kGravity_mps2 / max_thrust_n; }
};

/// The fusion's estimate at the control instant (the 1 kHz direct state).
struct EstimateSample {
  double t_s = 0.0;
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_mps = Eigen::Vector3d::Zero();
  /// Measured acceleration in N: C_nav_body (f_body - b_a) + g_nav (the DOB's x_dd).
  Eigen::Vector3d a_nav_mps2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_body = Eigen::Quaterniond::Identity();
};

/// What the controller tracks at one instant (the reference generator's output).
struct ReferenceSample {
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_nav_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

/// The autopilot input u = [phi, theta, r, T] (Paper 3 §4.5).
struct AttitudeThrustCommand {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double thrust_fraction = 0.0;  ///< 0..1 of VehicleParameters::max_thrust_n
};

/// Z-Y-X Euler angles (roll, pitch, yaw) of C_nav_body.
struct EulerZyx {
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

inline EulerZyx euler_zyx(const Eigen::Matrix3d& c_nav_body) {
  EulerZyx e;
  e.yaw_rad = std::atan2(c_nav_body(1, 0), c_nav_body(0, 0));
  e.pitch_rad = std::asin(std::clamp(-c_nav_body(2, 0), -1.0, 1.0));
  e.roll_rad = std::atan2(c_nav_body(2, 1), c_nav_body(2, 2));
  return e;
}

inline Eigen::Matrix3d rotation_zyx(const EulerZyx& e) {
  return (Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Wraps an angle into [-pi, pi).
inline double wrap_pi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

}  // namespace navbox::control
