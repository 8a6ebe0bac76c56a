#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sim/scenarios/cli_args.hpp"
#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/landmark_report.hpp"

namespace navbox::sim {

namespace {

LandmarkConfig parse_landmark(const CliArgs& args) {
  LandmarkConfig c;
  c.hours = args.number("hours", c.hours);
  c.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  c.gravity = !args.has("no-gravity");
  c.first_estimate_jacobians = !args.has("no-fej");
  const std::string rotation = args.text("rotation", "yaw");
  bool known = false;
  for (auto r : {estimation::SwitchRotation::kYawOnly, estimation::SwitchRotation::kFull,
                 estimation::SwitchRotation::kIdentity}) {
    if (rotation == estimation::rotation_name(r)) {
      c.rotation = r;
      known = true;
    }
  }
  if (!known) {
    throw std::invalid_argument("--rotation must be yaw, full or identity, got '" + rotation + "'");
  }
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

/// Seeds base.seed .. base.seed + count - 1 on all cores: per seed the
/// covariance bound (half maxima and the trend of the hourly maxima) and NEES.
int run_seeds(const LandmarkConfig& base, int count, const CliArgs& args) {
  std::vector<LandmarkConfig> configs(static_cast<std::size_t>(count), base);
  std::vector<LandmarkResult> results(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    configs[std::size_t(i)].seed = base.seed + std::uint64_t(i);
    configs[std::size_t(i)].progress_every_s = 0;
  }
  std::atomic<int> next{0}, done{0};
  const unsigned workers = std::min<unsigned>(unsigned(count), std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "flying %d seeds of %.1f h, %u at a time...\n", count, base.hours, workers);
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) {
        results[std::size_t(i)] = run_landmark_flight(configs[std::size_t(i)], FilterVariant::kUdDouble);
        std::fprintf(stderr, "  seed %llu done (%d / %d), %.0f s wall\n",
                     static_cast<unsigned long long>(configs[std::size_t(i)].seed), ++done, count,
                     results[std::size_t(i)].wall_s);
      }
    });
  }
  for (auto& t : pool) t.join();

  std::printf("%5s %9s %8s %8s %8s %14s %14s %9s %20s %11s %7s\n", "seed", "switches", "NEES p", "NEES v",
              "NEES att", "max3s 1st [m]", "max3s 2nd [m]", "2nd/1st", "hourly trend [um/h]", "leg med 2/1", "KS p");
  int held = 0;
  double worst_excess = -1e300;
  JsonWriter json;
  json.begin_object().value("scenario", "lr24h").value("sim_hours", base.hours).begin_array("seeds");
  for (int i = 0; i < count; ++i) {
    const LandmarkResult& r = results[std::size_t(i)];
    const Trend trend = position_trend(r);
    const double first = r.halves[0].position_3sigma_m, second = r.halves[1].position_3sigma_m;
    const double excess = first > 0.0 ? second / first - 1.0 : 0.0;
    const double first_median = peak_spread(r.leg_peaks_m[0]).median_m;
    const double median_shift =
        first_median > 0.0 ? peak_spread(r.leg_peaks_m[1]).median_m / first_median - 1.0 : 0.0;
    held += second <= first;
    worst_excess = std::max(worst_excess, excess);
    std::printf("%5llu %9llu %8.3f %8.3f %8.3f %14.7f %14.7f %+8.3f%% %10.2f +- %5.2f %+10.3f%% %7.3f\n",
                static_cast<unsigned long long>(configs[std::size_t(i)].seed),
                static_cast<unsigned long long>(r.counters.switches), r.stats.position.nees_mean(),
                r.stats.velocity.nees_mean(), r.stats.attitude.nees_mean(), first, second, 100.0 * excess,
                1e6 * trend.slope_per_h, 1e6 * trend.sigma_per_h, 100.0 * median_shift, leg_peaks_ks(r).p);
    write_landmark_json(json, configs[std::size_t(i)], r);
  }
  json.end_array()
      .value("second_half_not_above_first", held)
      .value("largest_second_half_excess", worst_excess)
      .end_object();
  std::printf("second-half max 3 sigma not above the first half's in %d of %d seeds (largest excess %+.3f %%)\n",
              held, count, 100.0 * worst_excess);
  save_json(json, args);
  return 0;
}

}  // namespace

int command_lr24h(int argc, char** argv) {
  const CliArgs args(argc, argv, 2, {"hours", "seed", "seeds", "rotation", "json", "plot"},
                     {"no-gravity", "no-fej"});
  LandmarkConfig c = parse_landmark(args);
  if (args.has("seeds")) {
    const double seeds = args.number("seeds", 1);
    if (!(seeds >= 1 && seeds <= 1000 && seeds == std::floor(seeds))) {
      throw std::invalid_argument("--seeds must be a whole number in [1, 1000]");
    }
    if (args.has("plot")) throw std::invalid_argument("--plot draws one run: drop --seeds, or pick one --seed");
    return run_seeds(c, int(seeds), args);
  }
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
  const CliArgs args(argc, argv, 2, {"hours", "seed", "rotation", "json"}, {"no-gravity", "no-fej"});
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
