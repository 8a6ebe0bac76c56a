#include <cstdio>
#include <stdexcept>
#include <thread>

#include "tests/sim/cli_args.hpp"
#include "tests/sim/commands.hpp"
#include "tests/sim/landmark_report.hpp"

namespace navbox::sim {

namespace {

LandmarkConfig parse_landmark(const CliArgs& args) {
  LandmarkConfig c;
  c.hours = args.number("hours", c.hours);
  c.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  c.gravity = !args.has("no-gravity");
  c.first_estimate_jacobians = !args.has("no-fej");
  if (!(c.hours > 0.0 && c.hours <= 240.0)) throw std::invalid_argument("--hours must be in (0, 240]");
  c.zoom_start_h = c.hours / 2.0;
  c.progress_every_s = c.hours >= 2.0 ? 3600 : 600;
  return c;
}

void save_json(JsonWriter& json, const CliArgs& args) {
  if (args.has("json") && !json.save(args.text("json"))) {
    throw std::runtime_error("cannot write " + args.text("json") + " (does its folder exist?)");
  }
}

}  // namespace

int command_lr24h(int argc, char** argv) {
  const CliArgs args(argc, argv, 2, {"hours", "seed", "json", "plot"}, {"no-gravity", "no-fej"});
  LandmarkConfig c = parse_landmark(args);
  c.record = args.has("plot");
  std::fprintf(stderr, "flying %.1f h among four landmarks with reference switching...\n", c.hours);
  const LandmarkResult r = run_landmark_flight(c, FilterVariant::kUdDouble);
  print_landmark_summary(r);
  JsonWriter json;
  write_landmark_json(json, c, r);
  save_json(json, args);
  if (args.has("plot")) save_landmark_plot(args.text("plot"), c, r);
  return 0;
}

int command_precision(int argc, char** argv) {
  const CliArgs args(argc, argv, 2, {"hours", "seed", "json"}, {"no-gravity", "no-fej"});
  const LandmarkConfig base = parse_landmark(args);
  const FilterVariant variants[4] = {FilterVariant::kUdFloat, FilterVariant::kUdDouble,
                                     FilterVariant::kNaiveFloat, FilterVariant::kNaiveDouble};
  LandmarkResult results[4];
  std::fprintf(stderr, "flying %.1f h four ways (LR-UD and naive, float and double), two at a time...\n",
               base.hours);
  for (int pair = 0; pair < 2; ++pair) {
    std::thread threads[2];
    for (int k = 0; k < 2; ++k) {
      const int i = 2 * pair + k;
      threads[k] = std::thread([&, i] {
        LandmarkConfig c = base;
        c.label = variant_name(variants[i]);
        results[i] = run_landmark_flight(c, variants[i]);
      });
    }
    for (auto& t : threads) t.join();
  }
  std::printf("%-13s %12s %10s %10s %9s %9s %9s\n", "variant", "rmse pos [m]", "psd viol.", "diverged",
              "NEES p", "NEES v", "NEES att");
  JsonWriter json;
  json.begin_object().value("scenario", "precision").value("sim_hours", base.hours);
  json.begin_object("variants");
  for (int i = 0; i < 4; ++i) {
    const LandmarkResult& r = results[i];
    std::printf("%-13s %12.5f %10llu %10s %9.3f %9.3f %9.3f\n", variant_name(variants[i]),
                r.stats.position.rmse_norm(), static_cast<unsigned long long>(r.psd_violations),
                r.diverged ? "yes" : "no", r.stats.position.nees_mean(), r.stats.velocity.nees_mean(),
                r.stats.attitude.nees_mean());
    json.begin_object(variant_name(variants[i]))
        .value("rmse_position_m", r.stats.position.rmse_norm())
        .value("rmse_velocity_mps", r.stats.velocity.rmse_norm())
        .value("psd_violations", static_cast<unsigned long long>(r.psd_violations))
        .value("diverged", r.diverged)
        .value("sim_hours", r.sim_hours)
        .value("switches", r.counters.switches)
        .value("nees_position", r.stats.position.nees_mean())
        .value("wall_s", r.wall_s)
        .end_object();
  }
  json.end_object();
  const double ud_f = results[0].stats.position.rmse_norm(), ud_d = results[1].stats.position.rmse_norm();
  const double rel = ud_d > 0.0 ? std::abs(ud_f - ud_d) / ud_d : 0.0;
  json.value("ud_float_vs_double_rmse_relative", rel).end_object();
  std::printf("LR-UD float vs double position RMSE: %.3f %% apart\n", 100.0 * rel);
  save_json(json, args);
  return 0;
}

}  // namespace navbox::sim
