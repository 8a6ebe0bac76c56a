// navbox-sim fly: a mission flown closed loop in virtual time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "sim/mission/mission.hpp"
#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/fly_report.hpp"
#include "sim/scenarios/report_figure.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

namespace {

struct FlyCommandLine {
  FlyConfig config;
  int seeds = 1;
  bool no_observer = false;
  std::string json_path, plot_path, tum_prefix;
};

FlyResult fly_one(const FlyConfig& c) {
  std::fprintf(stderr, "flying mission %s, seed %llu, observer %s%s...\n", c.mission.c_str(),
               static_cast<unsigned long long>(c.seed), c.observer ? "on" : "off", c.events ? "" : ", no events");
  return run_fly(c);
}

/// Largest distance between two truth tracks over their common length.
double max_track_difference(const FlyResult& a, const FlyResult& b) {
  double d = 0.0;
  const std::size_t n = std::min(a.truth_track.size(), b.truth_track.size());
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0;
    for (std::size_t i = 0; i < 3; ++i) s += (a.truth_track[k][i] - b.truth_track[k][i]) * (a.truth_track[k][i] - b.truth_track[k][i]);
    d = std::max(d, std::sqrt(s));
  }
  return d;
}

int run_fly_command(FlyCommandLine& line) {
  FlyConfig& c = line.config;
  c.observer = !line.no_observer;
  c.record = !line.plot_path.empty() || !line.tum_prefix.empty();
  const int seeds = line.seeds;

  JsonReport report = {{"command", "fly"}, {"mission", c.mission}};
  JsonReport runs = JsonReport::array();
  FlyResult first_run;  // the recorded run (with --plot or --tum)
  bool all_ok = true;
  double worst_tracking = 0.0, worst_clearance = std::numeric_limits<double>::infinity(), worst_touchdown = 0.0;
  for (int k = 0; k < seeds; ++k) {
    FlyConfig run = c;
    run.seed = c.seed + std::uint64_t(k);
    run.record = c.record && k == 0;
    const FlyResult r = fly_one(run);
    print_fly_summary(run, r);
    runs.push_back(fly_json(run, r));
    if (run.record) first_run = r;
    all_ok = all_ok && !r.crashed;
    worst_tracking = std::max(worst_tracking, r.tracking_rms_m);
    worst_clearance = std::min(worst_clearance, r.min_clearance_m);
    worst_touchdown = std::max(worst_touchdown, r.touchdown_speed_mps);
    if (c.mission == "switch") {
      FlyConfig base = run;
      base.events = false;
      base.record = false;
      const double shift = max_track_difference(r, fly_one(base));
      std::printf("  reference switch: truth moved %.4f m against the same flight without the switch\n", shift);
      runs.push_back({{"seed", run.seed}, {"switch_truth_shift_m", shift}});
    }
    if (c.mission == "disturbance" && c.observer) {
      FlyConfig off = run;
      off.observer = false;
      off.record = false;
      const FlyResult r_off = fly_one(off);
      print_fly_summary(off, r_off);
      runs.push_back(fly_json(off, r_off));
    }
  }
  report["runs"] = runs;
  if (seeds > 1) {
    std::printf("%d seeds: worst tracking RMS %.3f m, smallest clearance %.3f m, fastest touchdown %.2f m/s, %s\n",
                seeds, worst_tracking, worst_clearance, worst_touchdown, all_ok ? "no crash" : "CRASHES");
  }
  report["worst_tracking_rms_m"] = worst_tracking;
  report["min_clearance_m"] = worst_clearance;
  report["max_touchdown_speed_mps"] = worst_touchdown;
  report["all_safe"] = all_ok;
  const int status = all_ok ? 0 : 1;
  if (!line.tum_prefix.empty()) {
    write_tum(tum_path(line.tum_prefix, "truth"), first_run.series.truth_poses);
    write_tum(tum_path(line.tum_prefix, "estimate"), first_run.series.estimate_poses);
    write_tum(tum_path(line.tum_prefix, "reference"), first_run.series.reference_poses);
  }
  if (!line.plot_path.empty()) {
    const ReportFigure figure = report_figure(line.json_path, line.plot_path);
    report["plot"] = write_fly_series(figure.beside_json("_series.csv"), first_run);
    const int drawn = draw_report_figure("plot_fly.py", report, figure);
    return drawn != 0 ? drawn : status;
  }
  if (!line.json_path.empty()) save_json_report(report, line.json_path);
  return status;
}

}  // namespace

Command add_fly_command(CLI::App& program) {
  auto line = std::make_shared<FlyCommandLine>();
  FlyConfig& c = line->config;
  c.mission = "square";
  c.seed = 1;
  CLI::App* app = program.add_subcommand(
      "fly",
      "A mission flown closed loop on the LR-INS estimate: simulated quadrotor, autopilot behind the mock "
      "CAN bus, the real autopilot-link driver. Missions: square, window, gusts, failsafe (odometry dies), "
      "failsafe-fusion (the fusion dies), disturbance (2 m/s^2 step, also flown without the observer), "
      "switch (a reference switch in flight, compared with the same flight without it), hop. "
      "Exit status 1 when any run crashed, 2 when the --plot figure cannot be drawn.");
  app->add_option("--mission", c.mission, "the mission to fly")->check(CLI::IsMember(mission_names()));
  app->add_option("--seed", c.seed, "noise seed of the first run");
  app->add_option("--seeds", line->seeds, "fly this many seeds from --seed on and report the worst")
      ->check(CLI::Range(1, 1000));
  app->add_flag("--no-observer", line->no_observer, "fly without the disturbance observer");
  app->add_option("--json", line->json_path, "write the report as JSON to FILE")->option_text("FILE");
  app->add_option("--plot", line->plot_path,
                  "draw the first run into FILE.png with sim/plots/plot_fly.py (python3-matplotlib); its series "
                  "go beside the JSON report (--json, else FILE.json) as *_series.csv; exit status 2 when the "
                  "figure cannot be drawn")
      ->option_text("FILE.png");
  app->add_option("--tum", line->tum_prefix,
                  "write the first run's truth, estimate and reference (world frame, control rate) in TUM "
                  "format to PREFIX_truth.tum, PREFIX_estimate.tum and PREFIX_reference.tum")
      ->option_text("PREFIX");
  return {app, [line] { return run_fly_command(*line); }};
}

}  // namespace navbox::sim
