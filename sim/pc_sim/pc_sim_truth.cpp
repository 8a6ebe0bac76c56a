#include "sim/pc_sim/pc_sim_truth.hpp"

#include <cmath>

#include "sim/world/seed_streams.hpp"

namespace navbox::app {

PcSimTruth::PcSimTruth(std::uint64_t seed, double imu_rate_hz, double start_s)
    : flight_(std::make_unique<sim::ThesisFlight>(seed, imu_rate_hz)) {
  while (flight_->time_s() < start_s - 0.5 * double(flight_->dt_ns()) * 1e-9) (void)flight_->step();
}

PcSimTruth::PcSimTruth(std::uint64_t seed, double imu_rate_hz, const sim::Mission& mission) : mission_(mission) {
  sim::SimulatedQuadrotorOptions o;
  o.wind = mission.wind;
  o.dt_ns = std::llround(1e9 / imu_rate_hz);
  vehicle_ = std::make_unique<sim::SimulatedQuadrotor>(o, sim::derive_seed(seed, 200));
}

const sim::TruthState& PcSimTruth::step(const control::AttitudeThrustCommand& applied) {
  if (flight_) return flight_->step();
  while (next_event_ < mission_->events.size() && mission_->events[next_event_].t_s <= time_s()) {
    const sim::MissionEvent& e = mission_->events[next_event_++];
    if (e.kind == sim::MissionEvent::Kind::kDisturbanceStep) vehicle_->set_external_force_nav(e.force_nav_n);
  }
  return vehicle_->step(applied);
}

const sim::TruthState& PcSimTruth::state() const { return flight_ ? flight_->state() : vehicle_->state(); }
const sim::TruthState& PcSimTruth::previous() const { return flight_ ? flight_->previous() : vehicle_->previous(); }
std::int64_t PcSimTruth::dt_ns() const { return flight_ ? flight_->dt_ns() : vehicle_->dt_ns(); }

bool PcSimTruth::finished(double duration_s) const {
  return flight_ && (flight_->finished() || flight_->time_s() >= duration_s);
}

const char* PcSimTruth::phase() const {
  if (flight_) return flight_->phase_name(flight_->time_s());
  return vehicle_->on_ground() ? "on the ground" : "airborne";
}

}  // namespace navbox::app
