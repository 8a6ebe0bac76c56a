#include "sim/scenarios/flight_report.hpp"

#include <cstdio>

#include "sim/plots/csv_columns.hpp"

namespace navbox::sim {

namespace {

std::vector<double> to_vector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

void add_counters_json(JsonReport& report, const estimation::LrInsCounters& c,
                       const estimation::RejectionCounters& rej) {
  report["counters"] = {{"predictions", c.predictions},
                        {"clones_taken", c.clones_taken},
                        {"clones_marginalized", c.clones_marginalized},
                        {"clones_evicted", c.clones_evicted},
                        {"prfs_augmented", c.prfs_augmented},
                        {"prfs_dropped", c.prfs_dropped},
                        {"switches", c.switches},
                        {"delta_pose_updates", c.delta_pose_updates},
                        {"prf_updates", c.prf_updates},
                        {"reference_prf_updates", c.reference_prf_updates},
                        {"baro_updates", c.baro_updates},
                        {"gravity_updates", c.gravity_updates}};
  JsonReport rejections = JsonReport::object();
  for (std::size_t i = 0; i < std::size_t(estimation::Rejection::kCount); ++i) {
    if (rej.count[i] != 0) rejections[estimation::rejection_name(estimation::Rejection(i))] = rej.count[i];
  }
  report["rejections"] = rejections;
}

JsonReport flight_json(const FlightConfig& config, const FlightResult& r) {
  const PoseStatistics& s = r.stats;
  JsonReport report = {{"scenario", "flight"},
                       {"f_hz", config.f_hz},
                       {"delay_s", config.delay_s},
                       {"seed", config.seed},
                       {"duration_s", config.duration_s},
                       {"filter_hz", config.filter_hz},
                       {"gravity_pseudo_measurement", config.gravity},
                       {"first_estimate_jacobians", config.first_estimate_jacobians}};
  report["rmse"] = {{"position_m", to_vector(s.position.rmse())},
                    {"velocity_mps", to_vector(s.velocity.rmse())},
                    {"attitude_rad", to_vector(s.attitude.rmse())},
                    {"velocity_yaw_aligned_mps", to_vector(s.velocity_yaw_aligned.rmse())}};
  report["within_3sigma"] = {{"position", s.position.within_3sigma()},
                             {"velocity", s.velocity.within_3sigma()},
                             {"attitude", s.attitude.within_3sigma()}};
  report["nees"] = {{"position", s.position.nees_mean()},
                    {"velocity", s.velocity.nees_mean()},
                    {"attitude", s.attitude.nees_mean()}};
  report["nees_per_axis"] = {{"position", to_vector(s.position.axis_nees())},
                             {"velocity", to_vector(s.velocity.axis_nees())},
                             {"attitude", to_vector(s.attitude.axis_nees())}};
  report["max_slots"] = r.max_slots;
  report["samples"] = s.position.count();
  report["wall_s"] = r.wall_s;
  report["filter_heap_allocations"] = r.filter_allocations;
  add_counters_json(report, r.counters, r.rejections);
  return report;
}

void print_flight_summary(const FlightConfig& config, const FlightResult& r) {
  const PoseStatistics& s = r.stats;
  std::printf("flight f=%.2f Hz delay=%.3f s seed=%llu: %lld samples, %.1f s wall\n", config.f_hz,
              config.delay_s, static_cast<unsigned long long>(config.seed), s.position.count(),
              r.wall_s);
  std::printf("  %-10s %10s %10s %10s %10s %8s\n", "block", "rmse x", "rmse y", "rmse z",
              "in 3sigma", "NEES");
  auto row = [](const char* name, const BlockStatistics& b) {
    const auto e = b.rmse();
    std::printf("  %-10s %10.4f %10.4f %10.4f %9.2f%% %8.3f\n", name, e[0], e[1], e[2],
                100.0 * b.within_3sigma(), b.nees_mean());
  };
  row("pos [m]", s.position);
  row("vel [m/s]", s.velocity);
  row("att [rad]", s.attitude);
  const auto va = s.velocity_yaw_aligned.rmse();
  std::printf("  %-10s %10.4f %10.4f %10.4f   (truth rotated by the yaw error, as Paper 3 §5.1)\n",
              "vel aligned", va[0], va[1], va[2]);
  std::printf("  clones taken %llu, delta poses %llu, max slots %d, rejections %llu\n",
              static_cast<unsigned long long>(r.counters.clones_taken),
              static_cast<unsigned long long>(r.counters.delta_pose_updates), r.max_slots,
              static_cast<unsigned long long>(r.rejections.total()));
}

void write_flight_series(const std::filesystem::path& csv, const FlightResult& r) {
  const FlightSeries& s = r.series;
  std::vector<plots::CsvColumn> columns = {{"t_s", s.t_s}, {"noise_factor", s.noise_factor}};
  const char* axes[3] = {"x", "y", "z"};
  const char* angles[3] = {"roll", "pitch", "yaw"};
  auto add = [&](const char* what, const std::array<std::vector<double>, 3>& v, const char* const* names) {
    for (std::size_t i = 0; i < 3; ++i) columns.push_back({std::string(what) + "_" + names[i], v[i]});
  };
  add("p_true", s.p_true, axes);
  add("p_est", s.p_est, axes);
  add("v_true", s.v_true, axes);
  add("v_est", s.v_est, axes);
  add("att_true", s.rpy_true, angles);
  add("att_est", s.rpy_est, angles);
  add("e_p", s.e_p, axes);
  add("s3_p", s.s3_p, axes);
  add("e_v", s.e_v, axes);
  add("s3_v", s.s3_v, axes);
  add("e_att", s.e_att, angles);
  add("s3_att", s.s3_att, angles);
  plots::write_csv_columns(csv, columns);
}

}  // namespace navbox::sim
