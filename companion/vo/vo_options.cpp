#include "companion/vo/vo_options.hpp"

#include <cmath>

#include <CLI/CLI.hpp>

namespace navbox::vo {

namespace {

constexpr const char* kDescription =
    "navbox-vo is the companion's keyframe visual odometry daemon. With --source sim (on pc-sim) it "
    "subscribes rt/navbox/sim_camera_pose and rt/navbox/trigger, runs the keyframe VO sensor model of "
    "the simulated world on the real clock and publishes rt/navbox/delta_pose --delay S after each "
    "trigger; --source camera names the stereo camera VO, which this build does not contain. It stops "
    "cleanly on SIGINT/SIGTERM. Exit status: 0 clean stop, 1 DDS failure, 2 bad command line.";

/// The values parsed into VoOptions after CLI11 ran (a unit or a type apart).
struct ParsedValues {
  std::string source;
  double delay_s = 0.0;
};

ParsedValues default_values(const VoOptions& o) {
  return {.source = "", .delay_s = double(o.sensor.delay_ns) * 1e-9};
}

void add_vo_options(CLI::App& app, VoOptions& o, ParsedValues& v) {
  app.option_defaults()->always_capture_default();
  app.add_option("--source", v.source, "sim: the simulated VO (pc-sim); camera: the stereo camera VO")
      ->required()
      ->check(CLI::IsMember({"sim", "camera"}));
  app.add_option("--domain", o.domain_id, "DDS domain id, the board's (default 0)")->option_text("ID")->check(CLI::Range(0, 229));
  app.add_flag("--loopback", o.loopback,
               "loopback-only Cyclone config (127.0.0.1, unicast discovery); otherwise CYCLONEDDS_URI or "
               "Cyclone's defaults apply");
  app.add_option("--line", o.line, "trigger line of the camera");
  app.add_option("--f", o.expected_trigger_hz,
                 "trigger rate navbox-rt runs [Hz]; informational: the stats line compares it with the "
                 "measured rate")
      ->check(CLI::PositiveNumber);
  app.add_option("--delay", v.delay_s, "processing delay of the simulated VO [s]")->check(CLI::Range(0.0, 10.0));
  app.add_option("--sigma-pos", o.sensor.sigma_pos_m, "base position sigma [m] (Paper 3 §5.1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--sigma-att", o.sensor.sigma_att_rad, "base attitude sigma [rad]")->check(CLI::PositiveNumber);
  app.add_option("--keyframe-hold", o.sensor.keyframe_hold_s, "a keyframe is held this long [s]")
      ->check(CLI::PositiveNumber);
  app.add_flag_callback(
      "--frame-to-frame", [&o] { o.sensor.keyframes_enabled = false; },
      "no keyframes: each delta pose from the previous image");
  app.add_flag_callback(
      "--noise-bumps", [&o] { o.sensor.noise_factor_enabled = true; },
      "time-varying noise factor 1..100 (Paper 3 Fig. 13); off unless given");
  app.add_flag_callback(
      "--no-noise", [&o] { o.sensor.add_noise = false; }, "exact delta poses (covariance still declared)");
  app.add_option("--sensor", o.sensor.sensor_id, "odometry sensor index in the messages (default 0)")->option_text("ID");
  app.add_option("--seed", o.seed, "noise seed");
  app.add_option("--stats-period", o.stats_period_s, "period of the stats line on stderr [s]")
      ->check(CLI::PositiveNumber);
}

VoOptions default_options() {
  VoOptions o;
  o.sensor = sim::KeyframeVoOptions::paper3();
  o.sensor.noise_factor_enabled = false;
  return o;
}

}  // namespace

bool parse_vo_options(int argc, const char* const* argv, VoOptions& out, std::string& error) {
  VoOptions o = default_options();
  ParsedValues v = default_values(o);
  CLI::App app(kDescription, "navbox-vo");
  add_vo_options(app, o, v);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out = o;
    out.help = true;
    return true;
  } catch (const CLI::ParseError& e) {
    error = std::string(e.what()) + "\nRun 'navbox-vo --help' for the options.";
    return false;
  }
  o.source = v.source == "camera" ? VoSource::kCamera : VoSource::kSim;
  if (app.count("--delay") > 0) o.sensor.delay_ns = std::int64_t(std::llround(v.delay_s * 1e9));
  out = o;
  return true;
}

std::string vo_help() {
  VoOptions o = default_options();
  ParsedValues v = default_values(o);
  CLI::App app(kDescription, "navbox-vo");
  add_vo_options(app, o, v);
  return app.help();
}

}  // namespace navbox::vo
