#include "rt_core/app/rt_process.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "drivers/autopilot_can/autopilot_link.hpp"
#include "drivers/camera_trigger/camera_trigger_capture.hpp"
#include "hal/board/board.hpp"
#include "hal/linux/gpio_v2_edge_input.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/posix_rt_thread.hpp"
#include "hal/linux/socket_can.hpp"
#include "hal/linux/spidev_device.hpp"
#include "hal/mock/world/initial_estimate.hpp"
#include "hal/mock/world/seed_streams.hpp"
#include "rt_core/app/control_task.hpp"
#include "rt_core/app/filter_setup.hpp"
#include "rt_core/app/filter_task.hpp"
#include "rt_core/app/health_report.hpp"
#include "rt_core/app/imu_setup.hpp"
#include "rt_core/app/imu_task.hpp"
#include "rt_core/app/link_task.hpp"
#include "rt_core/app/mission_flight.hpp"
#include "rt_core/app/pc_sim_hardware.hpp"
#include "rt_core/app/static_alignment.hpp"
#include "rt_core/app/trigger_task.hpp"
#include "rt_core/app/world_task.hpp"
#include "rt_core/link/loopback_config.hpp"

namespace navbox::app {

namespace {

namespace lx = hal::linux_port;

std::atomic<bool> g_signalled{false};
void on_signal(int) { g_signalled.store(true); }

int start_failure(const char* what, const hal::Status& s, const char* hint = nullptr) {
  std::fprintf(stderr, "navbox-rt: %s: %s%s%s", what, hal::describe(s.code), s.what && s.what[0] ? " (" : "",
               s.what ? s.what : "");
  if (s.what && s.what[0]) std::fputc(')', stderr);
  if (s.sys_errno) std::fprintf(stderr, " [errno %d]", s.sys_errno);
  std::fputc('\n', stderr);
  if (hint) std::fprintf(stderr, "  %s\n", hint);
  return 1;
}

std::int64_t period_ns(double period_s) { return std::int64_t(period_s * 1e9 + 0.5); }

/// The threads started so far; stop() sets the flag and joins them all.
class ThreadSet {
 public:
  explicit ThreadSet(RtChannels& channels) : channels_(channels) {}
  ~ThreadSet() { stop(); }

  /// Starts body(arg) with attrs; false (and a message) if it could not be.
  bool start(const hal::RtThreadAttributes& attrs, hal::RtPolicy policy, void (*body)(void*), void* arg) {
    threads_.push_back(std::make_unique<lx::PosixRtThread>());
    lx::RtStartReport report;
    const hal::Status s = threads_.back()->start(attrs, policy, body, arg, report);
    if (!s) {
      start_failure(attrs.name, s,
                    "SCHED_FIFO needs root or CAP_SYS_NICE and an rtprio limit (ulimit -r); "
                    "pass --best-effort to run without real-time scheduling");
      if (report.message[0]) std::fprintf(stderr, "  %s\n", report.message);
      threads_.pop_back();
      return false;
    }
    if (attrs.priority > 0 && (!report.fifo_granted || (attrs.cpu >= 0 && !report.affinity_granted))) {
      std::fprintf(stderr, "navbox-rt: WARNING: thread %s runs best-effort: %s\n", attrs.name, report.message);
      downgraded_ = true;
    }
    return true;
  }
  void stop() {
    channels_.stop.store(true);
    for (auto it = threads_.rbegin(); it != threads_.rend(); ++it) (void)(*it)->join();
    threads_.clear();
  }
  [[nodiscard]] bool downgraded() const { return downgraded_; }

 private:
  RtChannels& channels_;
  std::vector<std::unique_ptr<lx::PosixRtThread>> threads_;
  bool downgraded_ = false;
};

}  // namespace

int run_rt_process(const RtOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  // --- the board -------------------------------------------------------------------------
  auto loaded = board::load_board(options.board_dir);
  if (auto* errors = std::get_if<std::vector<board::BoardError>>(&loaded)) {
    for (const auto& e : *errors) std::fprintf(stderr, "%s\n", board::format(e).c_str());
    std::fprintf(stderr, "navbox-rt: the board file has %zu error(s); fix them (navbox-board-check %s)\n",
                 errors->size(), options.board_dir.c_str());
    return 2;
  }
  const board::BoardConfig& b = std::get<board::BoardConfig>(loaded);
  if (b.role != board::Role::kRt || !b.imu || !b.trigger || !b.filter || !b.camera || b.trigger->gpio_lines.empty()) {
    std::fprintf(stderr, "navbox-rt: board '%s' is not an RT board with imu, trigger, filter and camera sections "
                 "(role = %s); navbox-rt runs on boards such as boards/pc-sim\n",
                 b.name.c_str(), std::string(board::to_string(b.role)).c_str());
    return 2;
  }
  const auto host_errors = board::check_against_host(b, lx::online_cpu_count());
  if (!host_errors.empty()) {
    for (const auto& e : host_errors) std::fprintf(stderr, "%s\n", board::format(e).c_str());
    std::fprintf(stderr, "navbox-rt: board '%s' does not fit this machine\n", b.name.c_str());
    return 2;
  }
  const hal::RtPolicy policy = options.best_effort ? hal::RtPolicy::kBestEffort : hal::RtPolicy::kStrict;
  const bool sim = b.hal_port == board::HalPort::kMock;
  const control::FlightControlOptions flight_options;
  std::optional<sim::Mission> mission;
  if (!options.mission.empty()) {
    if (!sim) {
      std::fprintf(stderr, "navbox-rt: --mission flies the simulated vehicle of the pc-sim board only; board '%s' "
                   "flies the real one (its missions come from the mission daemon)\n", b.name.c_str());
      return 2;
    }
    try {
      mission = sim::make_mission(options.mission, flight_options.vehicle.mass_kg);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "navbox-rt: --mission: %s\n", e.what());
      return 2;
    }
    for (const sim::MissionEvent& e : mission->events) {
      if (e.kind != sim::MissionEvent::Kind::kDisturbanceStep) {
        std::fprintf(stderr, "navbox-rt: mission '%s' injects failures into the fusion, which only the virtual-time "
                     "simulation can do (navbox-sim fly --mission %s); here, kill navbox-vo mid-flight to see the "
                     "failsafe\n", mission->name.c_str(), mission->name.c_str());
        return 2;
      }
    }
  }

  // --- memory ------------------------------------------------------------------------------
  lx::MemoryLockReport lock_report;
  if (const hal::Status s = lx::lock_process_memory(policy, lock_report); !s) {
    return start_failure("mlockall", s, "run as root or raise the memlock limit (ulimit -l), or pass --best-effort");
  }
  if (!lock_report.locked) std::fprintf(stderr, "navbox-rt: WARNING: memory not locked: %s\n", lock_report.message);

  lx::LinuxClock clock;
  auto channels = std::make_unique<RtChannels>();
  // The filter and, on pc-sim, the simulated camera use the board's extrinsics.
  const estimation::LrInsOptions filter_opts = filter_options(b);

  // --- devices -----------------------------------------------------------------------------
  std::unique_ptr<PcSimHardware> hardware;
  lx::SpidevDevice spidev;
  lx::GpioV2EdgeInput data_ready_line, trigger_lines;
  hal::SpiDevice* imu_spi = nullptr;
  hal::GpioEdgeInput* data_ready = nullptr;
  hal::GpioEdgeInput* trigger_gpio = nullptr;
  lx::SocketCan socket_can;
  hal::CanBus* can_bus = nullptr;
  if (sim) {
    PcSimOptions p;
    p.seed = options.seed;
    p.imu_model = b.imu->model;
    p.start_s = options.from_s;
    p.imu_rate_hz = b.imu->sample_rate_hz;
    p.camera_rate_hz = b.trigger->camera_rate_hz;
    p.trigger_line = b.trigger->gpio_lines.front();
    p.data_ready_line = b.imu->data_ready ? b.imu->data_ready->line : 1;
    p.camera = filter_opts.camera;
    p.mission = mission;
    hardware = std::make_unique<PcSimHardware>(p);
    imu_spi = &hardware->imu_spi();
    data_ready = b.imu->data_ready ? &hardware->imu_data_ready() : nullptr;
    trigger_gpio = &hardware->trigger_gpio();
    can_bus = &hardware->autopilot_bus();
  } else {
    if (const hal::Status s = spidev.open(b.imu->spi_device.c_str()); !s) {
      return start_failure(("IMU SPI device " + b.imu->spi_device).c_str(), s, "is spidev enabled in the device tree?");
    }
    imu_spi = &spidev;
    if (b.imu->data_ready) {
      const std::string chip = "/dev/" + b.imu->data_ready->chip;
      const std::uint32_t offset = b.imu->data_ready->line;
      lx::GpioV2LineOptions g;
      g.chip_path = chip.c_str();
      g.offsets = std::span<const std::uint32_t>(&offset, 1);
      if (const hal::Status s = data_ready_line.open(g); !s) return start_failure(("IMU data-ready line on " + chip).c_str(), s);
      data_ready = &data_ready_line;
    }
    const std::string chip = "/dev/" + b.trigger->gpio_chip;
    lx::GpioV2LineOptions g;
    g.chip_path = chip.c_str();
    g.offsets = std::span<const std::uint32_t>(b.trigger->gpio_lines.data(), b.trigger->gpio_lines.size());
    g.rising = b.trigger->edge != board::TriggerEdge::kFalling;
    g.falling = b.trigger->edge != board::TriggerEdge::kRising;
    g.debounce_us = b.trigger->debounce_us;
    if (const hal::Status s = trigger_lines.open(g); !s) return start_failure(("camera trigger lines on " + chip).c_str(), s);
    trigger_gpio = &trigger_lines;
    if (!b.can) {
      std::fprintf(stderr, "navbox-rt: board '%s' has no [can] section: the autopilot link needs one\n", b.name.c_str());
      return 2;
    }
    if (const hal::Status s = socket_can.open(b.can->interface.c_str()); !s) {
      return start_failure(("autopilot CAN interface " + b.can->interface).c_str(), s,
                           "is it up? ip link set can0 up type can bitrate 1000000");
    }
    can_bus = &socket_can;
  }

  // --- drivers -----------------------------------------------------------------------------
  const ImuStart imu = start_imu(*b.imu, *imu_spi, clock);
  if (!imu.driver) {
    std::fprintf(stderr, "navbox-rt: %s\n", imu.error.c_str());
    return 1;
  }
  if (!options.quiet) {
    std::printf("navbox-rt: board '%s': %s on %s at %.0f Hz, %s\n", b.name.c_str(), imu.driver->part_name(),
                b.imu->spi_device.c_str(), b.imu->sample_rate_hz,
                b.imu->data_ready ? "woken by its data-ready line" : "polled every period");
  }

  drivers::AutopilotLink autopilot(*can_bus);
  if (const hal::Status s = autopilot.start(); !s) return start_failure("autopilot link", s);

  std::vector<drivers::TriggerLineConfig> trigger_config;
  for (const unsigned line : b.trigger->gpio_lines) {
    trigger_config.push_back({line, b.trigger->edge == board::TriggerEdge::kFalling ? hal::Edge::kFalling : hal::Edge::kRising,
                              b.trigger->camera_rate_hz});
  }
  drivers::CameraTriggerCapture capture(trigger_config, clock);
  if (capture.configuration_error()) {
    std::fprintf(stderr, "navbox-rt: camera trigger capture: %s\n", capture.configuration_error());
    return 2;
  }

  // --- the filter --------------------------------------------------------------------------
  auto filter = std::make_unique<RtFilter>(filter_opts);
  estimation::InitialSigmas sigma;
  FilterTaskOptions filter_task_options;
  filter_task_options.period_ns = period_ns(b.thread("filter").period_s);
  filter_task_options.baro_sigma_m = b.filter->baro_sigma_m;
  // The barometer's datum is its mean over the first samples: its error is the
  // filter's initial height uncertainty relative to what the barometer reads.
  const double datum_sigma_m =
      filter_task_options.baro_sigma_m / std::sqrt(double(filter_task_options.baro_datum_samples));
  const std::int64_t t0_ns = clock.now_ns() + 300'000'000;  // threads are up well before
  if (sim) {
    // The simulated world hands the filter its initial pose with an error
    // drawn from the initial covariance (SITL's "home"), as the scenarios do.
    const sim::ImuNoise noise = imu_datasheet_noise(b.imu->model);
    sigma.pos_m = 1e-3;
    sigma.vel_mps = 0.01;
    sigma.att_rad = 0.01;
    sigma.accel_bias_mps2 = noise.accel_bias_init_sigma_mps2;
    sigma.gyro_bias_radps = noise.gyro_bias_init_sigma_radps;
    sigma.height_m = std::hypot(sigma.pos_m, datum_sigma_m);
    hardware->anchor(t0_ns);
    const auto x0 = sim::initial_estimate(hardware->truth(), sigma, sim::derive_seed(options.seed, 104));
    if (!filter->initialize(x0, t0_ns, sigma)) {
      std::fprintf(stderr, "navbox-rt: filter initialization refused the initial state\n");
      return 1;
    }
  } else {
    StaticAlignment alignment;
    if (const hal::Status s = align_at_rest(*imu.driver, clock, b.imu->sample_rate_hz, alignment); !s) {
      return start_failure("static alignment (keep the vehicle still at start-up)", s);
    }
    sigma = alignment.sigmas;
    sigma.height_m = std::hypot(sigma.pos_m, datum_sigma_m);
    if (!filter->initialize(alignment.x0, alignment.t_ns, sigma)) {
      std::fprintf(stderr, "navbox-rt: filter initialization refused the aligned state\n");
      return 1;
    }
  }

  // --- DDS ---------------------------------------------------------------------------------
  link::DdsLinkOptions link_options;
  link_options.domain_id = options.domain_id.value_or(std::uint32_t(b.dds.domain_id));
  if (options.loopback || b.dds.interface == "lo") link_options.config_xml = link::loopback_config_xml();
  link::DdsLink dds(link_options, channels->link_rings());
  if (const hal::Status s = dds.open(); !s) return start_failure("DDS", s, dds.error_detail());

  // --- threads -----------------------------------------------------------------------------
  const std::int64_t now_ns = clock.now_ns();
  channels->imu_source = channels->watchdog.add_source("imu", 20'000'000, t0_ns);
  channels->filter_source = channels->watchdog.add_source("filter", 100'000'000, t0_ns);
  channels->companion_source = channels->watchdog.add_source("companion", 1'000'000'000, now_ns + 5'000'000'000);

  const board::ThreadConfig& imu_thread = b.thread("imu");
  ImuTask imu_task(*imu.driver, data_ready, clock, *channels, {period_ns(imu_thread.period_s > 0 ? imu_thread.period_s : 1.0 / b.imu->sample_rate_hz)},
                   FilterTask::snapshot_of(*filter));
  TriggerTask trigger_task(capture, *trigger_gpio, clock, *channels, period_ns(1.0 / b.trigger->camera_rate_hz));
  FilterTask filter_task(*filter, clock, *channels, filter_task_options);
  LinkTask link_task(dds, clock, *channels);
  ControlTask control_task(clock, *channels, period_ns(b.thread("control").period_s), autopilot, flight_options,
                           &link_task.status());
  std::unique_ptr<WorldTask> world_task;
  if (sim) world_task = std::make_unique<WorldTask>(*hardware, clock, *channels, t0_ns);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ThreadSet threads(*channels);
  bool started = threads.start(board::rt_attributes(b.thread("link")), hal::RtPolicy::kBestEffort, &LinkTask::body, &link_task) &&
                 threads.start(board::rt_attributes(b.thread("filter")), policy, &FilterTask::body, &filter_task) &&
                 threads.start(board::rt_attributes(b.thread("control")), policy, &ControlTask::body, &control_task) &&
                 threads.start(board::rt_attributes(b.thread("trigger")), policy, &TriggerTask::body, &trigger_task) &&
                 threads.start(board::rt_attributes(imu_thread), policy, &ImuTask::body, &imu_task);
  if (started && world_task) {
    // The simulated hardware runs above the software that reads it, on the imu's CPU.
    hal::RtThreadAttributes w = board::rt_attributes(imu_thread);
    w.name = "world";
    w.priority = std::min(99, imu_thread.priority + 1);
    started = threads.start(w, policy, &WorldTask::body, world_task.get());
  }
  if (!started) return 1;

  // --- health line until the end -------------------------------------------------------------
  std::vector<TaskStats*> tasks{&imu_task.stats(), &trigger_task.stats(), &filter_task.stats(), &control_task.stats()};
  if (world_task) tasks.push_back(&world_task->stats());
  HealthReporter health(tasks, *channels, link_task, t0_ns);
  const std::int64_t end_ns = options.duration_s > 0 ? t0_ns + period_ns(options.duration_s) : INT64_MAX;
  std::int64_t next_line_ns = t0_ns + 1'000'000'000;
  std::optional<MissionFlight> flight;
  if (mission) flight.emplace(*mission, *channels, clock, t0_ns);
  while (!g_signalled.load() && clock.now_ns() < end_ns && !(world_task && world_task->flight_finished()) &&
         !(flight && flight->done())) {
    (void)clock.sleep_until_ns(std::min(end_ns, clock.now_ns() + (flight ? 20'000'000 : 100'000'000)));
    health.sample_error();
    if (flight) flight->step();
    executive::WatchdogEvent event;
    while (channels->watchdog_events.try_pop(event)) {
      std::fprintf(stderr, "navbox-rt: watchdog: %s %s (%.0f ms)\n", channels->watchdog.name(event.source),
                   event.kind == executive::WatchdogEventKind::kSilent ? "silent" : "back",
                   double(event.silent_for_ns) * 1e-6);
    }
    if (clock.now_ns() >= next_line_ns) {
      next_line_ns += 1'000'000'000;
      const std::int64_t line_ns = clock.now_ns();
      health.print_line(options.quiet ? nullptr : stdout, line_ns);
      auto sample = std::make_unique<link::Health>();  // main thread: not real-time
      health.fill(*sample, line_ns);
      (void)channels->health_out.try_push(*sample);
    }
  }
  threads.stop();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (flight) flight->print_summary(hardware->truth_source().max_touchdown_speed_mps());
  const std::string imu_rejections = rejections_json(*imu.driver);
  char extra[4096];
  std::snprintf(extra, sizeof extra,
                "  \"imu\": {\"part\": \"%s\", \"samples_ok\": %llu, \"samples_rejected\": %llu, "
                "\"data_ready_timeouts\": %llu, \"rejections\": {%s}},\n"
                "  \"trigger\": {\"exposures\": %llu},\n"
                "  \"autopilot\": {\"link\": \"%s\", \"setpoints_sent\": %llu, \"heartbeats\": %llu, \"status\": %llu},\n"
                "  \"best_effort\": %s,\n%s",
                imu.driver->part_name(), static_cast<unsigned long long>(imu_task.counters().samples_ok.load()),
                static_cast<unsigned long long>(imu_task.counters().samples_rejected.load()),
                static_cast<unsigned long long>(imu_task.counters().data_ready_timeouts.load()), imu_rejections.c_str(),
                static_cast<unsigned long long>(trigger_task.exposures()),
                drivers::link_state_name(control_task.autopilot_state()),
                static_cast<unsigned long long>(control_task.autopilot_counters().setpoints_sent),
                static_cast<unsigned long long>(control_task.autopilot_counters().heartbeats_accepted),
                static_cast<unsigned long long>(control_task.autopilot_counters().status_accepted),
                threads.downgraded() ? "true" : "false",
                flight ? flight->json(hardware->truth_source().max_touchdown_speed_mps()).c_str() : "");
  const bool written = health.print_final(stdout, options.json_file, b.name, wall_s, extra);
  std::printf("imu: %s, %llu samples, %llu rejected (%s), %llu data-ready timeouts (the wait for the first "
              "sample included)\n", imu.driver->part_name(),
              static_cast<unsigned long long>(imu_task.counters().samples_ok.load()),
              static_cast<unsigned long long>(imu_task.counters().samples_rejected.load()),
              rejection_summary(*imu.driver).c_str(),
              static_cast<unsigned long long>(imu_task.counters().data_ready_timeouts.load()));
  return written ? 0 : 1;
}

int navbox_rt_main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = parse_rt_options(argc, argv, exit_code);
  if (!options) return exit_code;
  return run_rt_process(*options);
}

}  // namespace navbox::app
