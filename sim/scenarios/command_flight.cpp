// navbox-sim flight: the 300 s flight of Paper 3 §5.1 / Figs. 13-14.
#include <cstdio>
#include <memory>
#include <string>

#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/flight_report.hpp"
#include "sim/scenarios/number_in.hpp"
#include "sim/scenarios/report_figure.hpp"
#include "sim/scenarios/tum_trajectory.hpp"

namespace navbox::sim {

namespace {

struct FlightCommandLine {
  FlightConfig config;
  bool no_gravity = false, no_fej = false;
  std::string json_path, plot_path, tum_prefix;
};

int run_flight_command(FlightCommandLine& line) {
  FlightConfig& c = line.config;
  c.gravity = !line.no_gravity;
  c.first_estimate_jacobians = !line.no_fej;
  c.record = !line.plot_path.empty() || !line.tum_prefix.empty();
  std::fprintf(stderr, "flying %.0f s of the thesis trajectory...\n", c.duration_s);
  const FlightResult r = run_flight(c);
  print_flight_summary(c, r);
  JsonReport report = flight_json(c, r);
  if (!line.tum_prefix.empty()) {
    write_tum(tum_path(line.tum_prefix, "truth"), r.series.truth_poses);
    write_tum(tum_path(line.tum_prefix, "estimate"), r.series.estimate_poses);
  }
  if (!line.plot_path.empty()) {
    const ReportFigure figure = report_figure(line.json_path, line.plot_path);
    const std::filesystem::path series = figure.beside_json("_series.csv");
    write_flight_series(series, r);
    report["plot"] = {{"series_csv", series.filename().string()}};
    return draw_report_figure("plot_flight.py", report, figure);
  }
  if (!line.json_path.empty()) save_json_report(report, line.json_path);
  return 0;
}

}  // namespace

Command add_flight_command(CLI::App& program) {
  auto line = std::make_shared<FlightCommandLine>();
  FlightConfig& c = line->config;
  c.seed = 1;
  CLI::App* app = program.add_subcommand(
      "flight",
      "Paper 3 §5.1 / Figs. 13-14: the 300 s flight (flip, slow square, random fast flight) with a "
      "keyframe delta-pose sensor at --f Hz and delay --delay, filtered by the LR-INS at --filter-hz.");
  app->add_option("--f", c.f_hz, "delta-pose rate [Hz]")->check(number_in(0.0, 100.0, Ends::kOpen));
  app->add_option("--delay", c.delay_s, "delay of each delta pose [s]")
      ->check(number_in(0.0, 0.4, Ends::kOpenAbove, "(clones are held 0.5 s)"));
  app->add_option("--seed", c.seed, "noise seed");
  app->add_option("--duration", c.duration_s, "flight time [s]")
      ->check(number_in(1.0, 300.0, Ends::kOpenBelow, "(the thesis flight is 300 s)"));
  app->add_option("--filter-hz", c.filter_hz, "filter cycle rate [Hz]")->check(CLI::Range(10.0, 1000.0));
  app->add_flag("--no-gravity", line->no_gravity, "no gravity pseudo-measurement");
  app->add_flag("--no-fej", line->no_fej,
                "every Jacobian at the current estimate (the thesis' plain EKF) instead of first-estimate "
                "Jacobians for the unobservable yaw");
  app->add_option("--json", line->json_path, "write the report as JSON to FILE")->option_text("FILE");
  app->add_option("--plot", line->plot_path,
                  "draw Figs. 13-14 into FILE.png with sim/plots/plot_flight.py (python3-matplotlib); the "
                  "series go beside the JSON report (--json, else FILE.json) as *_series.csv; exit status 2 "
                  "when the figure cannot be drawn")
      ->option_text("FILE.png");
  app->add_option("--tum", line->tum_prefix,
                  "write the truth and the estimate (navigation frame, filter rate) in TUM format to "
                  "PREFIX_truth.tum and PREFIX_estimate.tum")
      ->option_text("PREFIX");
  return {app, [line] { return run_flight_command(*line); }};
}

}  // namespace navbox::sim
