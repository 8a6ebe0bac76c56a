#include "sim/scenarios/fly_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "rt_core/control/flight_state.hpp"
#include "sim/plot/plot.hpp"

namespace navbox::sim {

JsonReport fly_json(const FlyConfig& config, const FlyResult& r) {
  JsonReport report = {{"tracking_rms_m", r.tracking_rms_m},
                       {"max_truth_deviation_m", r.max_truth_deviation_m},
                       {"min_clearance_m", r.min_clearance_m},
                       {"touchdown_speed_mps", r.touchdown_speed_mps},
                       {"states", r.states},
                       {"mission", r.mission},
                       {"seed", config.seed},
                       {"observer", config.observer},
                       {"mission_complete", r.mission_complete},
                       {"crashed", r.crashed},
                       {"tracking_max_m", r.tracking_max_m},
                       {"estimate_rms_m", r.estimate_rms_m},
                       {"emergency_latency_s", r.emergency_latency_s},
                       {"disturbance_max_deviation_m", r.disturbance_max_deviation_m},
                       {"disturbance_final_error_m", r.disturbance_final_error_m},
                       {"control_allocations", r.control_allocations},
                       {"flight_s", r.flight_s},
                       {"wall_s", r.wall_s}};
  JsonReport timeline = JsonReport::array();
  for (const auto& [t, s] : r.timeline) timeline.push_back({{"t_s", t}, {"state", s}});
  report["timeline"] = timeline;
  report["refusals"] = r.refusals;
  report["failures"] = r.failures;
  return report;
}

void print_fly_summary(const FlyConfig& config, const FlyResult& r) {
  std::printf("mission %s, seed %llu, observer %s: %s in %.1f s of flight (%.1f s wall)\n", r.mission.c_str(),
              static_cast<unsigned long long>(config.seed), config.observer ? "on" : "off",
              r.crashed ? "CRASHED" : (r.mission_complete ? "complete" : "not complete"), r.flight_s, r.wall_s);
  std::printf("  tracking (reference - estimate) RMS %.3f m, max %.3f m; truth deviation max %.3f m\n",
              r.tracking_rms_m, r.tracking_max_m, r.max_truth_deviation_m);
  std::printf("  estimate error RMS %.3f m; touchdown %.2f m/s", r.estimate_rms_m, r.touchdown_speed_mps);
  if (std::isfinite(r.min_clearance_m)) std::printf("; min clearance %.3f m", r.min_clearance_m);
  std::printf("\n");
  if (r.emergency_latency_s >= 0.0) {
    std::printf("  emergency landing %.2f s after the failure (%s)\n", r.emergency_latency_s,
                r.failures.empty() ? "?" : r.failures.front().c_str());
  }
  if (r.disturbance_max_deviation_m >= 0.0) {
    std::printf("  disturbance step: max deviation %.3f m, final error %.3f m\n", r.disturbance_max_deviation_m,
                r.disturbance_final_error_m);
  }
  std::printf("  states:");
  for (const auto& [t, s] : r.timeline) std::printf(" %.1f %s;", t, s.c_str());
  std::printf("\n");
  for (const auto& s : r.refusals) std::printf("  refused: %s\n", s.c_str());
}

void save_fly_plot(const std::string& path, const FlyConfig& config, const FlyResult& r) {
  using namespace navbox::plot;
  const FlySeries& s = r.series;
  const char* axes[3] = {"x", "y", "z"};
  const Rgb axis_colors[3] = {colors::kBlue, colors::kGreen, colors::kOrange};
  Figure fig(1400, 1800, 6);
  char title[160];
  std::snprintf(title, sizeof title, "navbox-sim fly --mission %s (seed %llu, observer %s)", r.mission.c_str(),
                static_cast<unsigned long long>(config.seed), config.observer ? "on" : "off");
  fig.title(title);
  Panel& top = fig.panel(0);
  top.title("top view: truth (solid), estimate (dashed), reference (dotted)").x_label("x [m]").y_label("y [m]");
  top.line(s.p_true[0], s.p_true[1], {.label = "truth", .color = colors::kBlue});
  top.line(s.p_est[0], s.p_est[1], {.label = "estimate", .color = colors::kGreen, .style = LineStyle::kDashed});
  top.line(s.p_ref[0], s.p_ref[1], {.label = "reference", .color = colors::kOrange, .style = LineStyle::kDotted});
  for (std::size_t i = 0; i < 3; ++i) {
    Panel& p = fig.panel(1 + i);
    p.title(std::string(axes[i]) + ": truth (solid), estimate (dashed), reference (dotted)").y_label("m");
    p.line(s.t_s, s.p_true[i], {.label = "truth", .color = axis_colors[i]});
    p.line(s.t_s, s.p_est[i], {.label = "estimate", .color = colors::kGreen, .style = LineStyle::kDashed});
    p.line(s.t_s, s.p_ref[i], {.label = "reference", .color = colors::kOrange, .style = LineStyle::kDotted});
  }
  Panel& err = fig.panel(4);
  err.title("tracking error |reference - estimate| (flying) and estimate error |estimate - truth|").y_label("m");
  err.line(s.t_s, s.tracking_error_m, {.label = "tracking", .color = colors::kBlue});
  err.line(s.t_s, s.estimate_error_m, {.label = "estimate", .color = colors::kOrange});
  if (std::isfinite(r.min_clearance_m)) {
    err.title("tracking error (flying), estimate error and the true clearance to the obstacles");
    std::vector<double> clearance(s.clearance_m);  // only near the obstacles: the rest is off scale
    for (double& c : clearance) c = c < 0.5 ? c : std::numeric_limits<double>::quiet_NaN();
    err.line(s.t_s, clearance, {.label = "clearance < 0.5 m", .color = colors::kRed});
  }
  Panel& st = fig.panel(5);
  std::string states_title = "state machine: ";
  for (int k = 0; k < int(control::kFlightStateCount); ++k) {
    states_title += std::to_string(k) + " " + control::flight_state_name(control::FlightState(k)) + (k + 1 < int(control::kFlightStateCount) ? ", " : "");
  }
  st.title(states_title).x_label("t [s]").y_label("state");
  st.line(s.t_s, s.state, {.label = "state", .color = colors::kBlue});
  st.line(s.t_s, s.thrust, {.label = "thrust fraction", .color = colors::kOrange});
  st.y_limits(-0.5, double(control::kFlightStateCount) - 0.5);
  fig.save_png(path);
}

}  // namespace navbox::sim
