#include "rt_core/app/rt_process.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/autopilot_can/autopilot_link.hpp"
#include "drivers/camera_trigger/camera_trigger_capture.hpp"
#include "hal/board/board.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/posix_rt_thread.hpp"
#include "messages/loopback_config.hpp"
#include "rt_core/app/control_task.hpp"
#include "rt_core/app/filter_setup.hpp"
#include "rt_core/app/filter_task.hpp"
#include "rt_core/app/health_report.hpp"
#include "rt_core/app/imu_setup.hpp"
#include "rt_core/app/imu_task.hpp"
#include "rt_core/app/link_task.hpp"
#include "rt_core/app/thread_set.hpp"
#include "rt_core/app/trigger_task.hpp"
#include "rt_core/control/vehicle_file.hpp"

namespace navbox::app {

const char* const kRtDescription =
    "navbox-rt - the real-time process of the navigation box.\n"
    "Runs the 1 kHz strapdown on the board's IMU, the camera-trigger capture, the LR-INS filter, the position "
    "controller with the autopilot link over CAN, and the DDS link to the companion daemons, each in its thread "
    "with the board file's priority and CPU.";

namespace {

namespace lx = hal::linux_port;

std::atomic<bool> g_signalled{false};
void on_signal(int) { g_signalled.store(true); }

/// Seconds (a period or a timeout) in nanoseconds.
std::int64_t ns_of(double seconds) { return std::int64_t(seconds * 1e9 + 0.5); }

/// The board of --board, checked for an RT process and against this host;
/// nullopt (after the errors) when it does not fit.
std::optional<board::BoardConfig> load_rt_board(const std::string& board_dir) {
  auto loaded = board::load_board(board_dir);
  if (auto* errors = std::get_if<std::vector<board::BoardError>>(&loaded)) {
    for (const auto& e : *errors) std::fprintf(stderr, "%s\n", board::format(e).c_str());
    std::fprintf(stderr, "navbox-rt: the board file has %zu error(s); fix them (navbox-board-check %s)\n",
                 errors->size(), board_dir.c_str());
    return std::nullopt;
  }
  board::BoardConfig b = std::get<board::BoardConfig>(std::move(loaded));
  if (b.role != board::Role::kRt || !b.imu || !b.trigger || !b.filter || !b.camera || b.trigger->gpio_lines.empty()) {
    std::fprintf(stderr, "navbox-rt: board '%s' is not an RT board with imu, trigger, filter and camera sections "
                 "(role = %s); navbox-rt runs on boards such as boards/overo-omap3730\n",
                 b.name.c_str(), std::string(board::to_string(b.role)).c_str());
    return std::nullopt;
  }
  const auto host_errors = board::check_against_host(b, lx::online_cpu_count());
  if (!host_errors.empty()) {
    for (const auto& e : host_errors) std::fprintf(stderr, "%s\n", board::format(e).c_str());
    std::fprintf(stderr, "navbox-rt: board '%s' does not fit this machine\n", b.name.c_str());
    return std::nullopt;
  }
  return b;
}

/// The vehicle file the board names, read before any thread and printed (even
/// with --quiet: what flies); nullopt (after the errors) when it is not valid.
std::optional<control::VehicleFile> load_rt_vehicle(const board::BoardConfig& b, const std::string& board_dir) {
  auto loaded = control::load_vehicle(b.vehicle_file);
  if (auto* errors = std::get_if<std::vector<board::BoardError>>(&loaded)) {
    for (const auto& e : *errors) std::fprintf(stderr, "%s\n", board::format(e).c_str());
    std::fprintf(stderr, "navbox-rt: the vehicle file of board '%s' has %zu error(s); fix them "
                 "(navbox-board-check %s)\n", b.name.c_str(), errors->size(), board_dir.c_str());
    return std::nullopt;
  }
  control::VehicleFile v = std::get<control::VehicleFile>(std::move(loaded));
  std::printf("navbox-rt: %s\n", control::summary(v).c_str());
  return v;
}

/// The members of the final JSON report on the IMU, the trigger and the autopilot.
nlohmann::json device_report(const drivers::ImuDriver& imu, const ImuTask& imu_task, const TriggerTask& trigger_task,
                             const ControlTask& control_task) {
  nlohmann::json rejections = nlohmann::json::object();
  std::array<drivers::ImuRejectionCount, drivers::kMaxImuRejectionReasons> counts{};
  const std::size_t n = imu.rejection_counts(counts);
  for (std::size_t i = 0; i < n; ++i) rejections[counts[i].reason] = counts[i].count;
  return {
      {"imu", {{"part", imu.part_name()},
               {"samples_ok", imu_task.counters().samples_ok.load()},
               {"samples_rejected", imu_task.counters().samples_rejected.load()},
               {"data_ready_timeouts", imu_task.counters().data_ready_timeouts.load()},
               {"rejections", rejections}}},
      {"trigger", {{"exposures", trigger_task.exposures()}}},
      {"autopilot", {{"link", drivers::link_state_name(control_task.autopilot_state())},
                     {"setpoints_sent", control_task.autopilot_counters().setpoints_sent},
                     {"heartbeats", control_task.autopilot_counters().heartbeats_accepted},
                     {"status", control_task.autopilot_counters().status_accepted}}},
  };
}

bool write_json(const std::string& file, const nlohmann::json& report) {
  std::ofstream out(file);
  out << report.dump(2) << '\n';
  if (!out) {
    std::fprintf(stderr, "navbox-rt: cannot write %s (does its folder exist?)\n", file.c_str());
    return false;
  }
  return true;
}

/// The process, one named step after the other (run()).
class RtProcess {
 public:
  RtProcess(const RtOptions& options, RtHardware& hardware) : options_(options), hardware_(hardware) {}

  int run() {
    const auto wall_start = std::chrono::steady_clock::now();
    auto b = load_rt_board(options_.board_dir);
    if (!b) return 2;
    board_ = std::move(*b);
    auto vehicle = load_rt_vehicle(board_, options_.board_dir);
    if (!vehicle) return 2;
    flight_options_ = vehicle->flight;
    watchdog_timeouts_ = vehicle->watchdog;
    policy_ = options_.best_effort ? hal::RtPolicy::kBestEffort : hal::RtPolicy::kStrict;
    if (const int s = lock_memory()) return s;
    channels_ = std::make_unique<RtChannels>();
    // The filter and, on pc-sim, the simulated camera use the board's extrinsics.
    filter_options_ = filter_options(board_);
    if (const int s = hardware_.open(board_, filter_options_, flight_options_.vehicle)) return s;
    if (const int s = start_drivers()) return s;
    if (const int s = initialize_filter()) return s;
    if (const int s = open_dds()) return s;
    return fly(wall_start);
  }

 private:
  int lock_memory() {
    lx::MemoryLockReport lock_report;
    if (const hal::Status s = lx::lock_process_memory(policy_, lock_report); !s) {
      return start_failure("mlockall", s, "run as root or raise the memlock limit (ulimit -l), or pass --best-effort");
    }
    if (!lock_report.locked) std::fprintf(stderr, "navbox-rt: WARNING: memory not locked: %s\n", lock_report.message);
    return 0;
  }

  /// The IMU (probed, self-tested, configured), the autopilot link and the
  /// trigger capture, on the hardware's devices.
  int start_drivers() {
    const RtDevices d = hardware_.devices();
    imu_ = start_imu(*board_.imu, *d.imu_spi, clock_);
    if (!imu_.driver) {
      std::fprintf(stderr, "navbox-rt: %s\n", imu_.error.c_str());
      return 1;
    }
    if (!options_.quiet) {
      std::printf("navbox-rt: board '%s': %s on %s at %.0f Hz, %s\n", board_.name.c_str(), imu_.driver->part_name(),
                  board_.imu->spi_device.c_str(), board_.imu->sample_rate_hz,
                  board_.imu->data_ready ? "woken by its data-ready line" : "polled every period");
    }
    autopilot_ = std::make_unique<drivers::AutopilotLink>(*d.autopilot_bus);
    if (const hal::Status s = autopilot_->start(); !s) return start_failure("autopilot link", s);

    std::vector<drivers::TriggerLineConfig> trigger_config;
    for (const unsigned line : board_.trigger->gpio_lines) {
      trigger_config.push_back(
          {line, board_.trigger->edge == board::TriggerEdge::kFalling ? hal::Edge::kFalling : hal::Edge::kRising,
           board_.trigger->camera_rate_hz});
    }
    capture_ = std::make_unique<drivers::CameraTriggerCapture>(trigger_config, clock_);
    if (capture_->configuration_error()) {
      std::fprintf(stderr, "navbox-rt: camera trigger capture: %s\n", capture_->configuration_error());
      return 2;
    }
    return 0;
  }

  /// The filter from the hardware's initial state, for threads starting at t0_ns_.
  int initialize_filter() {
    filter_ = std::make_unique<RtFilter>(filter_options_);
    filter_task_options_.period_ns = ns_of(board_.thread("filter").period_s);
    filter_task_options_.baro_sigma_m = board_.filter->baro_sigma_m;
    // The barometer's datum is its mean over the first samples: its error is the
    // filter's initial height uncertainty relative to what the barometer reads.
    const double datum_sigma_m =
        filter_task_options_.baro_sigma_m / std::sqrt(double(filter_task_options_.baro_datum_samples));
    t0_ns_ = clock_.now_ns() + 300'000'000;  // threads are up well before
    InitialState initial;
    if (const int s = hardware_.initial_state(*imu_.driver, clock_, board_, t0_ns_, datum_sigma_m, initial)) return s;
    if (!filter_->initialize(initial.x0, initial.t_ns, initial.sigma)) {
      std::fprintf(stderr, "navbox-rt: filter initialization refused the initial state\n");
      return 1;
    }
    return 0;
  }

  int open_dds() {
    link::DdsLinkOptions link_options;
    link_options.domain_id = options_.domain_id.value_or(std::uint32_t(board_.dds.domain_id));
    if (options_.loopback || board_.dds.interface == "lo") link_options.config_xml = link::loopback_config_xml();
    dds_ = std::make_unique<link::DdsLink>(link_options, channels_->link_rings());
    if (const hal::Status s = dds_->open(); !s) return start_failure("DDS", s, dds_->error_detail());
    return 0;
  }

  /// The threads, the main loop until the end, the final report.
  int fly(std::chrono::steady_clock::time_point wall_start) {
    RtChannels& channels = *channels_;
    const std::int64_t now_ns = clock_.now_ns();
    const control::WatchdogTimeouts& w = watchdog_timeouts_;
    channels.imu_source = channels.watchdog.add_source("imu", ns_of(w.imu_timeout_s), t0_ns_);
    channels.filter_source = channels.watchdog.add_source("filter", ns_of(w.filter_timeout_s), t0_ns_);
    channels.companion_source = channels.watchdog.add_source("companion", ns_of(w.companion_timeout_s),
                                                             now_ns + ns_of(w.companion_startup_s));

    const RtDevices d = hardware_.devices();
    const board::ThreadConfig& imu_thread = board_.thread("imu");
    ImuTask imu_task(*imu_.driver, d.imu_data_ready, clock_, channels,
                     {ns_of(imu_thread.period_s > 0 ? imu_thread.period_s : 1.0 / board_.imu->sample_rate_hz)},
                     FilterTask::snapshot_of(*filter_));
    TriggerTask trigger_task(*capture_, *d.trigger_gpio, clock_, channels,
                             ns_of(1.0 / board_.trigger->camera_rate_hz));
    FilterTask filter_task(*filter_, clock_, channels, filter_task_options_);
    LinkTask link_task(*dds_, clock_, channels);
    ControlTask control_task(clock_, channels, ns_of(board_.thread("control").period_s), *autopilot_,
                             flight_options_, &link_task.status());

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    ThreadSet threads(channels);
    const auto attrs = [&](const char* name) { return board::rt_attributes(board_.thread(name)); };
    const bool started =
        threads.start(attrs("link"), hal::RtPolicy::kBestEffort, &LinkTask::body, &link_task) &&
        threads.start(attrs("filter"), policy_, &FilterTask::body, &filter_task) &&
        threads.start(attrs("control"), policy_, &ControlTask::body, &control_task) &&
        threads.start(attrs("trigger"), policy_, &TriggerTask::body, &trigger_task) &&
        threads.start(board::rt_attributes(imu_thread), policy_, &ImuTask::body, &imu_task) &&
        hardware_.start_threads(threads, channels, clock_, board_, policy_, t0_ns_);
    if (!started) return 1;

    std::vector<TaskStats*> tasks{&imu_task.stats(), &trigger_task.stats(), &filter_task.stats(),
                                  &control_task.stats()};
    hardware_.add_task_stats(tasks);
    HealthReporter health(tasks, channels, link_task, t0_ns_);
    run_main_loop(health);
    threads.stop();

    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    nlohmann::json hardware_report = nlohmann::json::object();
    hardware_.report(hardware_report);
    health.print_final(stdout);
    std::printf("imu: %s, %llu samples, %llu rejected (%s), %llu data-ready timeouts (the wait for the first "
                "sample included)\n", imu_.driver->part_name(),
                static_cast<unsigned long long>(imu_task.counters().samples_ok.load()),
                static_cast<unsigned long long>(imu_task.counters().samples_rejected.load()),
                rejection_summary(*imu_.driver).c_str(),
                static_cast<unsigned long long>(imu_task.counters().data_ready_timeouts.load()));
    if (options_.json_file.empty()) return 0;
    nlohmann::json report = health.report_json(board_.name, wall_s);
    report.update(device_report(*imu_.driver, imu_task, trigger_task, control_task));
    report["best_effort"] = threads.downgraded();
    report.update(hardware_report);
    return write_json(options_.json_file, report) ? 0 : 1;
  }

  /// The main thread until a signal, --duration or the hardware's end: the
  /// hardware's step, the watchdog's events and the health line each second.
  void run_main_loop(HealthReporter& health) {
    RtChannels& channels = *channels_;
    const std::int64_t end_ns = options_.duration_s > 0 ? t0_ns_ + ns_of(options_.duration_s) : INT64_MAX;
    std::int64_t next_line_ns = t0_ns_ + 1'000'000'000;
    while (!g_signalled.load() && clock_.now_ns() < end_ns && !hardware_.finished()) {
      (void)clock_.sleep_until_ns(std::min(end_ns, clock_.now_ns() + hardware_.main_period_ns()));
      health.sample_error();
      hardware_.step_main();
      executive::WatchdogEvent event;
      while (channels.watchdog_events.try_pop(event)) {
        std::fprintf(stderr, "navbox-rt: watchdog: %s %s (%.0f ms)\n", channels.watchdog.name(event.source),
                     event.kind == executive::WatchdogEventKind::kSilent ? "silent" : "back",
                     double(event.silent_for_ns) * 1e-6);
      }
      if (clock_.now_ns() >= next_line_ns) {
        next_line_ns += 1'000'000'000;
        const std::int64_t line_ns = clock_.now_ns();
        health.print_line(options_.quiet ? nullptr : stdout, line_ns);
        auto sample = std::make_unique<link::Health>();  // main thread: not real-time
        health.fill(*sample, line_ns);
        (void)channels.health_out.try_push(*sample);
      }
    }
  }

  const RtOptions& options_;
  RtHardware& hardware_;
  board::BoardConfig board_;
  hal::RtPolicy policy_ = hal::RtPolicy::kStrict;
  lx::LinuxClock clock_;
  std::unique_ptr<RtChannels> channels_;
  estimation::LrInsOptions filter_options_;
  control::FlightControlOptions flight_options_;  ///< from the board's vehicle file
  control::WatchdogTimeouts watchdog_timeouts_;   ///< from the board's vehicle file
  ImuStart imu_;
  std::unique_ptr<drivers::AutopilotLink> autopilot_;
  std::unique_ptr<drivers::CameraTriggerCapture> capture_;
  std::unique_ptr<RtFilter> filter_;
  FilterTaskOptions filter_task_options_;
  std::int64_t t0_ns_ = 0;
  std::unique_ptr<link::DdsLink> dds_;
};

}  // namespace

int run_rt_process(const RtOptions& options, RtHardware& hardware) { return RtProcess(options, hardware).run(); }

}  // namespace navbox::app
