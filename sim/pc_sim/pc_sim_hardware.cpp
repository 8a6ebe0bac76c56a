#include "sim/pc_sim/pc_sim_hardware.hpp"

#include <array>

#include "sim/devices/adis16407/adis16407_model.hpp"
#include "sim/devices/adis16470/adis16470_model.hpp"
#include "sim/world/camera_geometry.hpp"
#include "sim/world/seed_streams.hpp"
#include "rt_core/control/autopilot_setpoint.hpp"
#include "rt_core/app/filter_setup.hpp"
#include "rt_core/estimation/barometric_height.hpp"

namespace navbox::app {

namespace {
constexpr double kTemperatureC = 25.0;

std::array<mock::GpioLineConfig, 1> one_line(std::uint32_t line) {
  return {mock::GpioLineConfig{line, mock::EdgeDetection::kRising}};
}

std::unique_ptr<sim::SimulatedImuChip> make_chip(board::ImuModel model) {
  if (model == board::ImuModel::kAdis16470) return std::make_unique<sim::Adis16470Model>();
  return std::make_unique<sim::Adis16407Model>();
}
}  // namespace

hal::Status SimulatedImuBus::configure(const hal::SpiConfig& config) {
  apply_pending();
  return chip_.configure(config);
}

hal::Status SimulatedImuBus::transfer(std::span<const hal::SpiSegment> segments) {
  apply_pending();
  return chip_.transfer(segments);
}

void SimulatedImuBus::apply_pending() {
  const std::uint64_t version = pending_.version();
  if (version == applied_version_) return;
  ChipSample s;
  if (!pending_.try_read(s)) return;  // the world is writing right now: the next transfer gets it
  applied_version_ = version;
  chip_.set_measurement(s.t_ns, s.omega_body_radps, s.f_body_mps2, kTemperatureC);
  chip_.set_pressure_mbar(s.pressure_mbar);
}

PcSimHardware::PcSimHardware(const PcSimOptions& options)
    : options_(options),
      truth_(options.mission ? PcSimTruth(options.seed, options.imu_rate_hz, *options.mission)
                             : PcSimTruth(options.seed, options.imu_rate_hz, options.start_s)),
      imu_model_(sim::ImuNoise{imu_datasheet_noise(options.imu_model)}, options.imu_rate_hz, sim::derive_seed(options.seed, 101)),
      camera_trigger_(sim::CameraTriggerOptions{options.trigger_line, options.camera_rate_hz,
                                                truth_.state().t_ns + 50'000'000, 4096}),
      chip_(make_chip(options.imu_model)),
      imu_bus_(*chip_),
      data_ready_gpio_(one_line(options.data_ready_line), mock::TimeMode::kRealTime),
      trigger_gpio_(one_line(options.trigger_line), mock::TimeMode::kRealTime),
      can_(2, mock::MockCanBusOptions{mock::TimeMode::kRealTime, 64}),
      autopilot_(can_.endpoint(1)),
      baro_(sim::BaroOptions{.sigma_m = options.baro_sigma_m, .rate_hz = options.baro_rate_hz,
                             .first_sample_ns = truth_.state().t_ns},
            sim::derive_seed(options.seed, 103)) {
  (void)autopilot_.start();
  start_ns_ = truth_.state().t_ns;
}

void PcSimHardware::tick(RtChannels& channels) {
  const sim::TruthState& truth = truth_.step(control::to_command(autopilot_.applied_command()));
  const std::int64_t t_ns = to_monotonic_ns(truth.t_ns);
  const estimation::ImuSample m = imu_model_.measure(truth);
  if (const auto b = baro_.update(truth)) {  // between conversions the sensor holds its value
    pressure_mbar_ = estimation::barometric_pressure_mbar(b->height_m, kDatumPressure_mbar);
  }
  imu_bus_.publish({t_ns, m.omega_body_radps, m.f_body_mps2, pressure_mbar_});
  data_ready_gpio_.inject_edge(t_ns, options_.data_ready_line, hal::Edge::kRising);  // the chip's data-ready pin

  TruthSample sample;
  sample.t_ns = t_ns;
  sample.p_nav_body_m = truth.p_nav_body_m;
  sample.v_nav_body_mps = truth.v_nav_body_mps;
  sample.q_nav_body = truth.q_nav_body;
  sample.phase = truth_.phase();
  channels.truth.write(sample);
  autopilot_.step(t_ns);

  if (const auto exposure = camera_trigger_.update(truth_.previous(), truth)) {
    estimation::TriggerEvent edge = *exposure;
    edge.t_ns = to_monotonic_ns(exposure->t_ns);
    trigger_gpio_.inject_exposure(edge);
    exposures_.store(exposures_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    if (const sim::TruthState* at = camera_trigger_.truth_at(exposure->seq)) {
      const sim::CameraPose c = sim::camera_pose(*at, options_.camera);
      link::SimCameraPose pose;
      pose.line = exposure->line;
      pose.seq = exposure->seq;
      pose.t_ns = edge.t_ns;
      pose.p_nav_cam_m = c.p_nav_cam_m;
      pose.q_nav_cam = c.q_nav_cam;
      if (!channels.sim_camera_poses.try_push(pose)) channels.sim_camera_poses_drops.count();
    }
  }
}

}  // namespace navbox::app
