#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/landmark_report.hpp"
#include "sim/scenarios/number_in.hpp"
#include "sim/scenarios/report_figure.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

namespace {

/// The options lr24h and precision share.
struct LandmarkCommandLine {
  LandmarkConfig config;
  std::string rotation = "yaw";
  int seeds = 0;  ///< lr24h --seeds; 0: one flight
  bool no_gravity = false, no_fej = false;
  std::string json_path, plot_path, tum_prefix;
};

void add_landmark_options(CLI::App& app, LandmarkCommandLine& line) {
  line.config.seed = 1;
  app.add_option("--hours", line.config.hours, "simulated flight time [h]")
      ->check(number_in(0.0, 240.0, Ends::kOpenBelow));
  app.add_option("--seed", line.config.seed, "noise seed");
  app.add_option("--rotation", line.rotation, "the reference switch's rotation (Paper 4 §3.3)")
      ->check(CLI::IsMember({"yaw", "full", "identity"}));
  app.add_flag("--no-gravity", line.no_gravity, "no gravity pseudo-measurement");
  app.add_flag("--no-fej", line.no_fej, "every Jacobian at the current estimate (the thesis' plain EKF)");
  app.add_option("--json", line.json_path, "write the report as JSON to FILE")->option_text("FILE");
}

/// The flight's configuration from the parsed options.
LandmarkConfig landmark_config(const LandmarkCommandLine& line) {
  LandmarkConfig c = line.config;
  c.gravity = !line.no_gravity;
  c.first_estimate_jacobians = !line.no_fej;
  for (auto r : {estimation::SwitchRotation::kYawOnly, estimation::SwitchRotation::kFull,
                 estimation::SwitchRotation::kIdentity}) {
    if (line.rotation == estimation::rotation_name(r)) c.rotation = r;
  }
  c.zoom_start_h = c.hours / 2.0;
  c.progress_every_s = c.hours >= 2.0 ? 3600 : 600;
  return c;
}

void save_json(const JsonReport& report, const LandmarkCommandLine& line) {
  if (!line.json_path.empty()) save_json_report(report, line.json_path);
}

/// Seeds base.seed .. base.seed + count - 1 on all cores: per seed the
/// covariance bound (half maxima and the trend of the hourly maxima) and NEES.
int run_seeds(const LandmarkConfig& base, int count, const LandmarkCommandLine& line) {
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
  JsonReport report = {{"scenario", "lr24h"}, {"sim_hours", base.hours}};
  JsonReport seeds = JsonReport::array();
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
    seeds.push_back(landmark_json(configs[std::size_t(i)], r));
  }
  report["seeds"] = seeds;
  report["second_half_not_above_first"] = held;
  report["largest_second_half_excess"] = worst_excess;
  std::printf("second-half max 3 sigma not above the first half's in %d of %d seeds (largest excess %+.3f %%)\n",
              held, count, 100.0 * worst_excess);
  save_json(report, line);
  return 0;
}

int run_lr24h_command(const LandmarkCommandLine& line) {
  LandmarkConfig c = landmark_config(line);
  if (line.seeds > 0) return run_seeds(c, line.seeds, line);
  c.record = !line.plot_path.empty() || !line.tum_prefix.empty();
  std::fprintf(stderr, "flying %.1f h among four landmarks with reference switching...\n", c.hours);
  const LandmarkResult r = run_landmark_flight(c, FilterVariant::kUdDouble);
  print_landmark_summary(r);
  JsonReport report = landmark_json(c, r);
  if (!line.tum_prefix.empty()) {
    write_tum(tum_path(line.tum_prefix, "truth"), r.series.truth_poses);
    write_tum(tum_path(line.tum_prefix, "estimate"), r.series.estimate_poses);
  }
  if (!line.plot_path.empty()) {
    const ReportFigure figure = report_figure(line.json_path, line.plot_path);
    report["plot"] = write_landmark_series(figure, c, r);
    return draw_report_figure("plot_landmark.py", report, figure);
  }
  save_json(report, line);
  return 0;
}

int run_precision_command(const LandmarkCommandLine& line) {
  const LandmarkConfig base = landmark_config(line);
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
  JsonReport report = {{"scenario", "precision"}, {"sim_hours", base.hours}};
  JsonReport variant_reports = JsonReport::object();
  for (int i = 0; i < 4; ++i) {
    const LandmarkResult& r = results[i];
    std::printf("%-13s %12.5f %10llu %10s %9.3f %9.3f %9.3f\n", variant_name(variants[i]),
                r.stats.position.rmse_norm(), static_cast<unsigned long long>(r.psd_violations),
                r.diverged ? "yes" : "no", r.stats.position.nees_mean(), r.stats.velocity.nees_mean(),
                r.stats.attitude.nees_mean());
    variant_reports[variant_name(variants[i])] = {{"rmse_position_m", r.stats.position.rmse_norm()},
                                                  {"rmse_velocity_mps", r.stats.velocity.rmse_norm()},
                                                  {"psd_violations", r.psd_violations},
                                                  {"diverged", r.diverged},
                                                  {"sim_hours", r.sim_hours},
                                                  {"switches", r.counters.switches},
                                                  {"nees_position", r.stats.position.nees_mean()},
                                                  {"wall_s", r.wall_s}};
  }
  report["variants"] = variant_reports;
  const double ud_f = results[0].stats.position.rmse_norm(), ud_d = results[1].stats.position.rmse_norm();
  const double rel = ud_d > 0.0 ? std::abs(ud_f - ud_d) / ud_d : 0.0;
  report["ud_float_vs_double_rmse_relative"] = rel;
  std::printf("LR-UD float vs double position RMSE: %.3f %% apart\n", 100.0 * rel);
  save_json(report, line);
  return 0;
}

}  // namespace

Command add_lr24h_command(CLI::App& program) {
  auto line = std::make_shared<LandmarkCommandLine>();
  CLI::App* app = program.add_subcommand(
      "lr24h",
      "Paper 4 §4.1 / Table 1: the landmark flight with reference switching; NEES, covariance bounds and "
      "the trend of the hourly 3 sigma maxima (default 24 h).");
  add_landmark_options(*app, *line);
  CLI::Option* seeds = app->add_option("--seeds", line->seeds,
                                       "fly K seeds from --seed on, on all cores, and print one row each")
                           ->option_text("K")
                           ->check(CLI::Range(1, 1000));
  CLI::Option* plot =
      app->add_option("--plot", line->plot_path,
                      "draw Paper 4 Figs. 1-2 into FILE.png (one run) with sim/plots/plot_landmark.py "
                      "(python3-matplotlib); the series go beside the JSON report (--json, else FILE.json) as "
                      "*_series.csv and *_zoom.csv; exit status 2 when the figure cannot be drawn")
          ->option_text("FILE.png");
  CLI::Option* tum = app->add_option("--tum", line->tum_prefix,
                                     "write the truth and the estimate (world frame of the landmarks, 1 Hz; one "
                                     "run) in TUM format to PREFIX_truth.tum and PREFIX_estimate.tum")
                         ->option_text("PREFIX");
  seeds->excludes(plot);
  seeds->excludes(tum);
  return {app, [line] { return run_lr24h_command(*line); }};
}

Command add_precision_command(CLI::App& program) {
  auto line = std::make_shared<LandmarkCommandLine>();
  CLI::App* app = program.add_subcommand(
      "precision", "The landmark flight four ways: LR-UD float and double, naive dense EKF float and double.");
  add_landmark_options(*app, *line);
  return {app, [line] { return run_precision_command(*line); }};
}

}  // namespace navbox::sim
