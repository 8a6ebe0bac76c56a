// Where the pc-sim board's truth comes from: either the thesis' 300 s flight
// replayed (the thesis' trajectory; the autopilot's commands do
// not move it), or — with a mission — the simulated quadrotor of
// sim/vehicle flown closed loop by the autopilot's applied command, i.e.
// by navbox-rt's own control thread through the real autopilot-link driver
// and the mock CAN bus. The world's disturbance events of the mission are
// applied here, at their mission time.
#pragma once

#include <memory>
#include <optional>

#include "sim/mission/mission.hpp"
#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/world/thesis_flight.hpp"

namespace navbox::app {

class PcSimTruth {
 public:
  /// The thesis flight from start_s on (advanced there in virtual time).
  PcSimTruth(std::uint64_t seed, double imu_rate_hz, double start_s);
  /// The mission's vehicle, at rest on the ground at the origin.
  PcSimTruth(std::uint64_t seed, double imu_rate_hz, const sim::Mission& mission);

  /// One tick with the command the autopilot flies now.
  const sim::TruthState& step(const control::AttitudeThrustCommand& applied);
  [[nodiscard]] const sim::TruthState& state() const;
  [[nodiscard]] const sim::TruthState& previous() const;
  [[nodiscard]] std::int64_t dt_ns() const;
  [[nodiscard]] double time_s() const { return double(state().t_ns) * 1e-9; }
  /// The thesis flight ended (a mission ends when navbox-rt's main thread says so).
  [[nodiscard]] bool finished(double duration_s) const;
  [[nodiscard]] const char* phase() const;
  /// Closed loop: the vehicle (nullptr for the thesis flight).
  [[nodiscard]] const sim::SimulatedQuadrotor* vehicle() const { return vehicle_.get(); }
  /// Closed loop: true vertical speed of the hardest touchdown so far.
  [[nodiscard]] double max_touchdown_speed_mps() const {
    return vehicle_ ? vehicle_->max_touchdown_speed_mps() : 0.0;
  }

 private:
  std::unique_ptr<sim::ThesisFlight> flight_;
  std::unique_ptr<sim::SimulatedQuadrotor> vehicle_;
  std::optional<sim::Mission> mission_;
  std::size_t next_event_ = 0;
};

}  // namespace navbox::app
