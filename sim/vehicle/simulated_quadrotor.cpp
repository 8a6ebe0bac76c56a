#include "sim/vehicle/simulated_quadrotor.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/vehicle/quadrotor_aerodynamics.hpp"
#include "sim/world/gravity.hpp"
#include "sim/world/seed_streams.hpp"

namespace navbox::sim {
namespace {

constexpr std::uint64_t kAutopilotStream = 11;
constexpr std::uint64_t kWindStream = 12;
constexpr std::int64_t kMinDt_ns = 100'000;     // 10 kHz
constexpr std::int64_t kMaxDt_ns = 10'000'000;  // 100 Hz

bool dt_valid(std::int64_t dt_ns) { return dt_ns >= kMinDt_ns && dt_ns <= kMaxDt_ns; }

bool start_valid(const SimulatedQuadrotorOptions& o) {
  return o.initial_p_nav_m.allFinite() && std::isfinite(o.initial_yaw_rad) &&
         std::isfinite(o.initial_rotor_hover_fraction) && o.initial_rotor_hover_fraction >= 0.0 &&
         std::isfinite(o.ground.height_m);
}

/// The options with every invalid part replaced by its default.
SimulatedQuadrotorOptions checked(const SimulatedQuadrotorOptions& o) {
  SimulatedQuadrotorOptions c = o;
  if (!o.vehicle.valid()) c.vehicle = QuadrotorParameters{};
  if (!dt_valid(o.dt_ns)) c.dt_ns = SimulatedQuadrotorOptions{}.dt_ns;
  if (!start_valid(o)) {
    const SimulatedQuadrotorOptions d;
    c.initial_p_nav_m = d.initial_p_nav_m;
    c.initial_yaw_rad = d.initial_yaw_rad;
    c.initial_rotor_hover_fraction = d.initial_rotor_hover_fraction;
    c.ground.height_m = d.ground.height_m;
  }
  if (!c.ground.gear.valid()) c.ground.gear = LandingGearOptions{};
  // A gear too stiff for the tick is softened until it fits (rates ∝ s).
  c.ground.gear = GroundContact::fitted_gear(c.ground.gear, c.vehicle, c.dt_ns);
  return c;
}

bool starts_on_ground(const SimulatedQuadrotorOptions& c) {
  return c.initial_p_nav_m.z() <= c.ground.height_m;
}

}  // namespace

TruthState SimulatedQuadrotor::initial_state(const SimulatedQuadrotorOptions& c) {
  TruthState s;
  s.t_ns = 0;
  s.p_nav_body_m = c.initial_p_nav_m;
  if (starts_on_ground(c)) s.p_nav_body_m.z() = c.ground.height_m;
  s.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(c.initial_yaw_rad, Eigen::Vector3d::UnitZ()));
  // At rest, held by the ground (or a hand): the IMU reads −g.
  s.f_body_mps2 = s.q_nav_body.conjugate() * (-g_nav_mps2());
  s.a_nav_body_mps2.setZero();
  return s;
}

SimulatedQuadrotor::SimulatedQuadrotor(const SimulatedQuadrotorOptions& options, std::uint64_t seed)
    : options_valid_(options.vehicle.valid() && dt_valid(options.dt_ns) && start_valid(options) &&
                     GroundContact::valid_for(options.ground, options.vehicle, options.dt_ns)),
      vehicle_(checked(options).vehicle),
      dt_ns_(checked(options).dt_ns),
      dt_s_(static_cast<double>(dt_ns_) * 1e-9),
      state_(initial_state(checked(options))),
      previous_(state_),
      autopilot_(options.autopilot, vehicle_, 1.0 / dt_s_, state_.q_nav_body,
                 derive_seed(seed, kAutopilotStream)),
      motors_(vehicle_.motor_time_constant_s, vehicle_.motor_max_thrust_n(), dt_s_,
              checked(options).initial_rotor_hover_fraction * 0.25 * vehicle_.weight_n()),
      airframe_(vehicle_.arm_length_m, vehicle_.yaw_moment_per_thrust_m,
                vehicle_.motor_max_thrust_n()),
      wind_(options.wind, dt_ns_, derive_seed(seed, kWindStream)),
      ground_(checked(options).ground, vehicle_, dt_ns_, state_) {
  options_valid_ = options_valid_ && autopilot_.options_valid() && wind_.options_valid();
}

void SimulatedQuadrotor::set_external_force_nav(const Eigen::Vector3d& f_nav_n) {
  if (!f_nav_n.allFinite()) {
    ++counters_.refused_external_forces;
    return;
  }
  external_force_nav_n_ = f_nav_n;
}

const TruthState& SimulatedQuadrotor::step(const control::AttitudeThrustCommand& applied) {
  ++counters_.ticks;
  const QuadrotorParameters& p = vehicle_;
  const TruthState& s0 = state_;

  // 1–2. Autopilot on the signals of the tick that ended at t0; motors.
  const Eigen::Vector4d& command_n =
      autopilot_.update(applied, HeldImuSignals{s0.omega_body_radps, s0.f_body_mps2});
  const Eigen::Vector4d& thrust_n = motors_.advance(command_n);
  const Eigen::Vector4d wrench = airframe_.wrench(thrust_n);

  // 3. Forces at t0, in B.
  const Eigen::Matrix3d c_nav_body = s0.q_nav_body.toRotationMatrix();
  const Eigen::Vector3d v_air_body =
      c_nav_body.transpose() * (s0.v_nav_body_mps - wind_.wind_nav_mps());
  Eigen::Vector3d force_body(0.0, 0.0, wrench[0]);
  force_body += rotor_drag_body_n(p, rotor_speed_ratio(p, thrust_n), v_air_body);
  force_body += body_drag_body_n(p, v_air_body);
  force_body += c_nav_body.transpose() * external_force_nav_n_;

  // 4. Rotation: J ω̇ = τ − ω × Jω of the rotors (the ground adds its own).
  const Eigen::Vector3d& j = p.inertia_kgm2;
  const Eigen::Vector3d omega0 = omega_body_radps_;
  const Eigen::Vector3d torque = wrench.tail<3>();
  const Eigen::Vector3d omega_dot =
      (torque - omega0.cross(j.cwiseProduct(omega0))).cwiseQuotient(j);

  // 5. The ground adds its wrench; propagate_zoh inside.
  previous_ = state_;
  state_ =
      ground_.advance(previous_, omega0, force_body / p.mass_kg, omega_dot, &omega_body_radps_);
  wind_.advance();
  return state_;
}

}  // namespace navbox::sim
