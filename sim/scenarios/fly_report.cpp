#include "sim/scenarios/fly_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "rt_core/control/flight_state.hpp"
#include "sim/plots/csv_columns.hpp"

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

JsonReport write_fly_series(const std::filesystem::path& csv, const FlyResult& r) {
  const FlySeries& s = r.series;
  std::vector<plots::CsvColumn> columns = {{"t_s", s.t_s},
                                           {"state", s.state},
                                           {"tracking_error_m", s.tracking_error_m},
                                           {"estimate_error_m", s.estimate_error_m},
                                           {"thrust_fraction", s.thrust},
                                           {"clearance_m", s.clearance_m}};
  const char* axes[3] = {"x", "y", "z"};
  for (const auto& [what, v] : {std::pair{"p_true", &s.p_true}, {"p_est", &s.p_est}, {"p_ref", &s.p_ref}}) {
    for (std::size_t i = 0; i < 3; ++i) columns.push_back({std::string(what) + "_" + axes[i] + "_m", (*v)[i]});
  }
  plots::write_csv_columns(csv, columns);
  JsonReport state_names = JsonReport::array();
  for (int k = 0; k < int(control::kFlightStateCount); ++k) {
    state_names.push_back(control::flight_state_name(control::FlightState(k)));
  }
  return {{"series_csv", csv.filename().string()},
          {"mission", r.mission},
          {"min_clearance_m", r.min_clearance_m},
          {"state_names", state_names}};
}

}  // namespace navbox::sim
