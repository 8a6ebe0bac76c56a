#include "sim/scenarios/flight_report.hpp"

#include <cstdio>

#include "sim/plot/plot.hpp"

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

void save_flight_plot(const std::string& path, const FlightConfig& config, const FlightResult& r) {
  using namespace navbox::plot;
  const FlightSeries& s = r.series;
  const char* axes[3] = {"x", "y", "z"};
  const char* angles[3] = {"roll", "pitch", "yaw"};
  const Rgb axis_colors[3] = {colors::kBlue, colors::kGreen, colors::kOrange};
  Figure fig(1400, 2400, 8);
  char title[160];
  std::snprintf(title, sizeof(title), "LR-INS flight: f = %.1f Hz, delay = %.0f ms, seed %llu",
                config.f_hz, config.delay_s * 1e3, static_cast<unsigned long long>(config.seed));
  fig.title(title);
  fig.panel(0).title("delta pose noise factor").y_label("factor").line(s.t_s, s.noise_factor, {.label = "s(t)"});
  auto truth_est = [&](int panel, const char* name, const char* unit,
                       const std::array<std::vector<double>, 3>& truth,
                       const std::array<std::vector<double>, 3>& est, const char* const* labels) {
    Panel& p = fig.panel(std::size_t(panel));
    p.title(std::string(name) + ": truth (solid), estimate (dashed)").y_label(unit);
    for (std::size_t i = 0; i < 3; ++i) {
      p.line(s.t_s, truth[i], {.label = std::string(labels[i]), .color = axis_colors[i]});
      p.line(s.t_s, est[i], {.color = axis_colors[i], .style = LineStyle::kDashed});
    }
  };
  truth_est(1, "position", "m", s.p_true, s.p_est, axes);
  truth_est(2, "velocity", "m/s", s.v_true, s.v_est, axes);
  truth_est(3, "attitude", "rad", s.rpy_true, s.rpy_est, angles);
  auto error_panel = [&](int panel, const char* name, const char* unit,
                         const std::array<std::vector<double>, 3>& e,
                         const std::array<std::vector<double>, 3>& s3, const char* const* labels) {
    Panel& p = fig.panel(std::size_t(panel));
    p.title(std::string(name) + " error (solid) and 3 sigma (dotted)").y_label(unit);
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<double> neg(s3[i].size());
      for (std::size_t k = 0; k < neg.size(); ++k) neg[k] = -s3[i][k];
      p.line(s.t_s, e[i], {.label = std::string(labels[i]), .color = axis_colors[i]});
      p.line(s.t_s, s3[i], {.color = axis_colors[i], .style = LineStyle::kDotted});
      p.line(s.t_s, neg, {.color = axis_colors[i], .style = LineStyle::kDotted});
    }
  };
  error_panel(4, "position", "m", s.e_p, s.s3_p, axes);
  error_panel(5, "velocity", "m/s", s.e_v, s.s3_v, axes);
  error_panel(6, "attitude", "rad", s.e_att, s.s3_att, angles);
  // Zoom on the velocity error of the slow square (Fig. 14's scale).
  Panel& zoom = fig.panel(7);
  zoom.title("velocity error, 16-150 s (zoom)").x_label("t [s]").y_label("m/s").x_limits(16, 150);
  for (std::size_t i = 0; i < 3; ++i) {
    zoom.line(s.t_s, s.e_v[i], {.label = std::string(axes[i]), .color = axis_colors[i]});
  }
  zoom.y_limits(-0.1, 0.1);
  fig.save_png(path);
}

}  // namespace navbox::sim
