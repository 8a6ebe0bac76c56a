#include "sim/pc_sim/pc_sim_rt_hardware.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hal/board/board.hpp"
#include "rt_core/app/filter_setup.hpp"
#include "sim/world/initial_estimate.hpp"
#include "sim/world/seed_streams.hpp"

namespace navbox::app {

StartStatus PcSimRtHardware::load_mission(double mass_kg) {
  if (command_line_.mission.empty()) return 0;
  try {
    mission_ = sim::make_mission(command_line_.mission, mass_kg);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "navbox-rt: --mission: %s\n", e.what());
    return 2;
  }
  for (const sim::MissionEvent& e : mission_->events) {
    if (e.kind != sim::MissionEvent::Kind::kDisturbanceStep) {
      std::fprintf(stderr, "navbox-rt: mission '%s' injects failures into the fusion, which only the virtual-time "
                   "simulation can do (navbox-sim fly --mission %s); here, kill navbox-vo mid-flight to see the "
                   "failsafe\n", mission_->name.c_str(), mission_->name.c_str());
      return 2;
    }
  }
  return 0;
}

StartStatus PcSimRtHardware::open(const board::BoardConfig& b, const estimation::LrInsOptions& filter,
                                  const control::VehicleParameters& vehicle) {
  if (b.hal_port != board::HalPort::kMock) {
    std::fprintf(stderr, "navbox-rt: board '%s' is a real board (hal_port = %s): run it with navbox-rt; "
                 "navbox-rt-sim flies the simulated hardware of a hal_port = mock board such as boards/pc-sim\n",
                 b.name.c_str(), std::string(board::to_string(b.hal_port)).c_str());
    return 2;
  }
  if (const StartStatus s = load_mission(vehicle.mass_kg)) return s;
  PcSimOptions p;
  p.seed = command_line_.seed;
  p.imu_model = b.imu->model;
  p.start_s = command_line_.from_s;
  p.imu_rate_hz = b.imu->sample_rate_hz;
  p.camera_rate_hz = b.trigger->camera_rate_hz;
  p.trigger_line = b.trigger->gpio_lines.front();
  p.data_ready_line = b.imu->data_ready ? b.imu->data_ready->line : 1;
  p.camera = filter.camera;
  p.mission = mission_;
  hardware_ = std::make_unique<PcSimHardware>(p);
  uses_data_ready_ = b.imu->data_ready.has_value();
  return 0;
}

RtDevices PcSimRtHardware::devices() {
  RtDevices d;
  d.imu_spi = &hardware_->imu_spi();
  d.imu_data_ready = uses_data_ready_ ? &hardware_->imu_data_ready() : nullptr;
  d.trigger_gpio = &hardware_->trigger_gpio();
  d.autopilot_bus = &hardware_->autopilot_bus();
  return d;
}

StartStatus PcSimRtHardware::initial_state(drivers::ImuDriver& /*imu*/, hal::Clock& /*clock*/,
                                           const board::BoardConfig& b, std::int64_t t0_ns, double datum_sigma_m,
                                           InitialState& out) {
  const drivers::ImuNoise noise = imu_datasheet_noise(b.imu->model);
  out.sigma.pos_m = 1e-3;
  out.sigma.vel_mps = 0.01;
  out.sigma.att_rad = 0.01;
  out.sigma.accel_bias_mps2 = noise.accel_bias_init_sigma_mps2;
  out.sigma.gyro_bias_radps = noise.gyro_bias_init_sigma_radps;
  out.sigma.height_m = std::hypot(out.sigma.pos_m, datum_sigma_m);
  hardware_->anchor(t0_ns);
  out.x0 = sim::initial_estimate(hardware_->truth(), out.sigma, sim::derive_seed(command_line_.seed, 104));
  out.t_ns = t0_ns;
  return 0;
}

bool PcSimRtHardware::start_threads(ThreadSet& threads, RtChannels& channels, hal::Clock& clock,
                                    const board::BoardConfig& b, hal::RtPolicy policy, std::int64_t t0_ns) {
  world_task_ = std::make_unique<WorldTask>(*hardware_, clock, channels, t0_ns);
  // The simulated hardware runs above the software that reads it, on the imu's CPU.
  const board::ThreadConfig& imu_thread = b.thread("imu");
  hal::RtThreadAttributes w = board::rt_attributes(imu_thread);
  w.name = "world";
  w.priority = std::min(99, imu_thread.priority + 1);
  if (!threads.start(w, policy, &WorldTask::body, world_task_.get())) return false;
  if (mission_) flight_.emplace(*mission_, channels, clock, t0_ns);
  return true;
}

void PcSimRtHardware::add_task_stats(std::vector<TaskStats*>& tasks) {
  if (world_task_) tasks.push_back(&world_task_->stats());
}

void PcSimRtHardware::step_main() {
  if (flight_) flight_->step();
}

bool PcSimRtHardware::finished() const {
  return (world_task_ && world_task_->flight_finished()) || (flight_ && flight_->done());
}

void PcSimRtHardware::report(nlohmann::json& final_report) const {
  if (!flight_) return;
  const double touchdown_mps = hardware_->truth_source().max_touchdown_speed_mps();
  flight_->print_summary(touchdown_mps);
  final_report["flight"] = flight_->json(touchdown_mps);
}

}  // namespace navbox::app
