// navbox-sim fly: a mission flown closed loop in virtual time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/scenarios/cli_args.hpp"
#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/fly_report.hpp"

namespace navbox::sim {

namespace {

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

}  // namespace

int command_fly(int argc, char** argv) {
  const CliArgs args(argc, argv, 2, {"mission", "seed", "seeds", "json", "plot"}, {"no-observer"});
  FlyConfig c;
  c.mission = args.text("mission", "square");
  (void)make_mission(c.mission, 1.0);  // unknown names fail here, with the list
  c.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  const double seeds = args.number("seeds", 1);
  if (!(seeds >= 1 && seeds <= 1000 && seeds == std::floor(seeds))) {
    throw std::invalid_argument("--seeds must be a whole number in [1, 1000]");
  }
  c.observer = !args.has("no-observer");
  c.record = args.has("plot");

  JsonWriter json;
  json.begin_object().value("command", "fly").value("mission", c.mission);
  json.begin_array("runs");
  bool all_ok = true;
  double worst_tracking = 0.0, worst_clearance = std::numeric_limits<double>::infinity(), worst_touchdown = 0.0;
  for (int k = 0; k < int(seeds); ++k) {
    FlyConfig run = c;
    run.seed = c.seed + std::uint64_t(k);
    run.record = c.record && k == 0;
    const FlyResult r = fly_one(run);
    print_fly_summary(run, r);
    write_fly_json(json, run, r);
    if (run.record) save_fly_plot(args.text("plot"), run, r);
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
      json.begin_object().value("seed", static_cast<unsigned long long>(run.seed)).value("switch_truth_shift_m", shift).end_object();
    }
    if (c.mission == "disturbance" && c.observer) {
      FlyConfig off = run;
      off.observer = false;
      off.record = false;
      const FlyResult r_off = fly_one(off);
      print_fly_summary(off, r_off);
      write_fly_json(json, off, r_off);
    }
  }
  json.end_array();
  if (seeds > 1) {
    std::printf("%d seeds: worst tracking RMS %.3f m, smallest clearance %.3f m, fastest touchdown %.2f m/s, %s\n",
                int(seeds), worst_tracking, worst_clearance, worst_touchdown, all_ok ? "no crash" : "CRASHES");
  }
  json.value("worst_tracking_rms_m", worst_tracking)
      .value("min_clearance_m", worst_clearance)
      .value("max_touchdown_speed_mps", worst_touchdown)
      .value("all_safe", all_ok);
  json.end_object();
  if (args.has("json") && !json.save(args.text("json"))) {
    throw std::runtime_error("cannot write " + args.text("json") + " (does its folder exist?)");
  }
  return all_ok ? 0 : 1;
}

}  // namespace navbox::sim
