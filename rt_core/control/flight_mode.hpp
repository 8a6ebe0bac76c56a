// Flight modes (Paper 2 §2.2: configurations of the interpolation velocity
// and the reference filter, "e.g. fast, careful, accurate by decreasing
// velocity", set for each path segment individually; Paper 3 §4.5: v_max, the
// filter's lambda, the waypoint radius and dwell time, the tracking threshold
// R of the speed law). Header-only.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace navbox::control {

enum class FlightModeId : std::uint8_t { kFast = 0, kCareful = 1, kAccurate = 2 };
inline constexpr std::size_t kFlightModeCount = 3;

struct FlightMode {
  double max_speed_mps = 0.5;           ///< v_max of the interpolation point
  double max_vertical_speed_mps = 0.4;  ///< |v_z| limit of the interpolation point
  double max_yaw_rate_radps = 0.5;      ///< speed of the yaw interpolation
  double bandwidth_radps = 2.0;         ///< lambda of the reference filter
  double tracking_radius_m = 0.5;       ///< R of the speed law: the reference waits beyond it
  double waypoint_radius_m = 0.15;      ///< waypoint monitor radius ...
  double dwell_s = 0.5;                 ///< ... and minimum time inside it

  [[nodiscard]] bool valid() const {
    auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
    return pos(max_speed_mps) && pos(max_vertical_speed_mps) && pos(max_yaw_rate_radps) &&
           pos(bandwidth_radps) && pos(tracking_radius_m) && pos(waypoint_radius_m) &&
           std::isfinite(dwell_s) && dwell_s >= 0.0;
  }
};

/// One entry per FlightModeId, fastest first.
struct FlightModeTable {
  std::array<FlightMode, kFlightModeCount> modes{{
      // fast: open spaces
      {.max_speed_mps = 1.5,
       .max_vertical_speed_mps = 0.8,
       .max_yaw_rate_radps = 1.0,
       .bandwidth_radps = 3.0,
       .tracking_radius_m = 1.0,
       .waypoint_radius_m = 0.3,
       .dwell_s = 0.1},
      // careful: indoors, take-off and landing
      {.max_speed_mps = 0.5,
       .max_vertical_speed_mps = 0.4,
       .max_yaw_rate_radps = 0.5,
       .bandwidth_radps = 2.0,
       .tracking_radius_m = 0.5,
       .waypoint_radius_m = 0.15,
       .dwell_s = 0.5},
      // accurate: windows, narrow passages
      {.max_speed_mps = 0.2,
       .max_vertical_speed_mps = 0.2,
       .max_yaw_rate_radps = 0.3,
       .bandwidth_radps = 1.5,
       .tracking_radius_m = 0.3,
       .waypoint_radius_m = 0.05,
       .dwell_s = 1.0},
  }};

  [[nodiscard]] const FlightMode& operator[](FlightModeId id) const {
    return modes[static_cast<std::size_t>(id)];
  }
  [[nodiscard]] FlightMode& operator[](FlightModeId id) {
    return modes[static_cast<std::size_t>(id)];
  }
  [[nodiscard]] bool valid() const {
    for (const auto& m : modes) {
      if (!m.valid()) return false;
    }
    return true;
  }
};

/// True for the ids above (a value read from a message may be anything).
inline bool known_flight_mode(FlightModeId id) {
  return static_cast<std::size_t>(id) < kFlightModeCount;
}

}  // namespace navbox::control
