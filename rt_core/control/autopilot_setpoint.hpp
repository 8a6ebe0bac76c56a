// The controller's command u = [roll, pitch, yaw rate, thrust] as the
// autopilot protocol's setpoint (drivers/autopilot_can/PROTOCOL.md) and back:
// the same four fields in the same units, one conversion for the control
// thread, the simulated vehicle and the virtual-time runner.
#pragma once

#include "drivers/autopilot_can/autopilot_protocol.hpp"
#include "rt_core/control/control_types.hpp"

namespace navbox::control {

inline drivers::autopilot_can::AttitudeThrustSetpoint to_setpoint(const AttitudeThrustCommand& c) {
  return {.roll_rad = c.roll_rad, .pitch_rad = c.pitch_rad, .yaw_rate_radps = c.yaw_rate_radps,
          .thrust_fraction = c.thrust_fraction};
}

inline AttitudeThrustCommand to_command(const drivers::autopilot_can::AttitudeThrustSetpoint& s) {
  return {.roll_rad = s.roll_rad, .pitch_rad = s.pitch_rad, .yaw_rate_radps = s.yaw_rate_radps,
          .thrust_fraction = s.thrust_fraction};
}

}  // namespace navbox::control
