// Paper 3 Fig. 15: mean RMSE of position and velocity over runs for each
// delta-pose frequency f and measurement delay d, on all cores.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/flight_scenario.hpp"
#include "sim/scenarios/json_report.hpp"
#include "sim/scenarios/number_in.hpp"
#include "sim/scenarios/report_figure.hpp"

namespace navbox::sim {

namespace {

constexpr double kDelayStep_s = 0.005;  // dt of Paper 3 §5.1

struct MontecarloCommandLine {
  int runs = 20;  ///< per cell; 2 with --quick unless given
  bool quick = false;
  int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  double duration_s = 300.0;
  std::string json_path, plot_path;
  CLI::Option* runs_option = nullptr;
};

struct Cell {
  double f_hz = 0.0, delay_s = 0.0;
  int runs = 0;
  double rmse_position_m = 0.0, rmse_velocity_mps = 0.0;
};

std::vector<Cell> make_grid(bool quick, int runs) {
  const std::vector<double> freqs = quick ? std::vector<double>{10.0, 2.0}
                                          : std::vector<double>{15.0, 12.0, 9.5, 7.0, 5.0, 3.0, 2.0, 1.0};
  const int delays = quick ? 2 : 5;
  std::vector<Cell> grid;
  for (double f : freqs) {
    const double lo = kDelayStep_s, hi = 1.0 / f - kDelayStep_s;
    for (int k = 0; k < delays; ++k) {
      Cell c;
      c.f_hz = f;
      // On the 5 ms grid, from dt to 1/f - dt.
      c.delay_s = std::round((lo + (hi - lo) * k / (delays - 1)) / kDelayStep_s) * kDelayStep_s;
      c.runs = runs;
      grid.push_back(c);
    }
  }
  return grid;
}

int run_montecarlo_command(const MontecarloCommandLine& line) {
  const bool quick = line.quick;
  const int runs = quick && line.runs_option->count() == 0 ? 2 : line.runs;
  const int threads = line.threads;
  const double duration = line.duration_s;
  std::vector<Cell> grid = make_grid(quick, runs);
  const int total = int(grid.size()) * runs;
  std::vector<double> pos(static_cast<std::size_t>(total)), vel(static_cast<std::size_t>(total));
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  std::fprintf(stderr, "%zu cells x %d runs = %d flights of %.0f s on %d threads\n", grid.size(), runs,
               total, duration, threads);
  auto worker = [&] {
    for (int job = next++; job < total; job = next++) {
      const Cell& cell = grid[std::size_t(job / runs)];
      FlightConfig c;
      c.f_hz = cell.f_hz;
      c.delay_s = cell.delay_s;
      c.seed = std::uint64_t(1000 + job % runs);
      c.duration_s = duration;
      const FlightResult r = run_flight(c);
      pos[std::size_t(job)] = r.stats.position.rmse_norm();
      vel[std::size_t(job)] = r.stats.velocity_yaw_aligned.rmse_norm();
      const int d = ++done;
      std::lock_guard<std::mutex> lock(print);
      if (d % std::max(1, total / 40) == 0 || d == total) {
        std::fprintf(stderr, "  %d / %d flights done\n", d, total);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  JsonReport report = {
      {"scenario", "montecarlo"},
      {"runs_per_cell", runs},
      {"duration_s", duration},
      {"velocity_metric", "RMS of the velocity error norm, truth rotated by the yaw error (Paper 3 §5.1)"}};
  JsonReport cells = JsonReport::array();
  std::printf("%8s %9s %6s %16s %18s\n", "f [Hz]", "delay [s]", "runs", "rmse pos [m]", "rmse vel [m/s]");
  for (std::size_t i = 0; i < grid.size(); ++i) {
    Cell& c = grid[i];
    for (int k = 0; k < runs; ++k) {
      c.rmse_position_m += pos[i * std::size_t(runs) + std::size_t(k)] / runs;
      c.rmse_velocity_mps += vel[i * std::size_t(runs) + std::size_t(k)] / runs;
    }
    std::printf("%8.2f %9.3f %6d %16.4f %18.4f\n", c.f_hz, c.delay_s, c.runs, c.rmse_position_m,
                c.rmse_velocity_mps);
    cells.push_back({{"f_hz", c.f_hz},
                     {"delay_s", c.delay_s},
                     {"runs", c.runs},
                     {"rmse_position_m", c.rmse_position_m},
                     {"rmse_velocity_mps", c.rmse_velocity_mps}});
  }
  report["cells"] = cells;
  if (!line.plot_path.empty()) {
    return draw_report_figure("plot_montecarlo.py", report, report_figure(line.json_path, line.plot_path));
  }
  if (!line.json_path.empty()) save_json_report(report, line.json_path);
  return 0;
}

}  // namespace

Command add_montecarlo_command(CLI::App& program) {
  auto line = std::make_shared<MontecarloCommandLine>();
  CLI::App* app = program.add_subcommand(
      "montecarlo",
      "Paper 3 Fig. 15: mean RMSE of position and velocity over f = 15..1 Hz and delay = dt..1/f-dt "
      "(dt = 5 ms), --runs flights per cell, on all cores.");
  line->runs_option =
      app->add_option("--runs", line->runs, "flights per cell (2 with --quick)")->check(CLI::Range(1, 1000));
  app->add_flag("--quick", line->quick, "a small grid (2 x 2 cells)");
  app->add_option("--threads", line->threads, "flights flown at a time")
      ->default_str("one per CPU")
      ->check(CLI::Range(1, 256));
  app->add_option("--duration", line->duration_s, "flight time [s]")
      ->check(number_in(1.0, 300.0, Ends::kOpenBelow));
  app->add_option("--json", line->json_path, "write the report as JSON to FILE")->option_text("FILE");
  app->add_option("--plot", line->plot_path,
                  "draw the RMSE curves from the JSON report (--json, else FILE.json) into FILE.png with "
                  "sim/plots/plot_montecarlo.py (python3-matplotlib); exit status 2 when it cannot be drawn")
      ->option_text("FILE.png");
  return {app, [line] { return run_montecarlo_command(*line); }};
}

}  // namespace navbox::sim
