#include "sim/scenarios/flight_report.hpp"

#include <cstdio>

#include "sim/plot/plot.hpp"

namespace navbox::sim {

namespace {

std::vector<double> to_vector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void write_block(JsonWriter& json, const char* key, const BlockStatistics& b, bool rmse) {
  if (rmse) {
    json.array(key, to_vector(b.rmse()));
  } else {
    json.value(key, b.within_3sigma());
  }
}

}  // namespace

void write_counters_json(JsonWriter& json, const estimation::LrInsCounters& c,
                         const estimation::RejectionCounters& rej) {
  json.begin_object("counters")
      .value("predictions", c.predictions)
      .value("clones_taken", c.clones_taken)
      .value("clones_marginalized", c.clones_marginalized)
      .value("clones_evicted", c.clones_evicted)
      .value("prfs_augmented", c.prfs_augmented)
      .value("prfs_dropped", c.prfs_dropped)
      .value("switches", c.switches)
      .value("delta_pose_updates", c.delta_pose_updates)
      .value("prf_updates", c.prf_updates)
      .value("reference_prf_updates", c.reference_prf_updates)
      .value("baro_updates", c.baro_updates)
      .value("gravity_updates", c.gravity_updates)
      .end_object();
  json.begin_object("rejections");
  for (std::size_t i = 0; i < std::size_t(estimation::Rejection::kCount); ++i) {
    if (rej.count[i] != 0) {
      json.value(estimation::rejection_name(estimation::Rejection(i)), rej.count[i]);
    }
  }
  json.end_object();
}

void write_flight_json(JsonWriter& json, const FlightConfig& config, const FlightResult& r) {
  const PoseStatistics& s = r.stats;
  json.begin_object()
      .value("scenario", "flight")
      .value("f_hz", config.f_hz)
      .value("delay_s", config.delay_s)
      .value("seed", static_cast<unsigned long long>(config.seed))
      .value("duration_s", config.duration_s)
      .value("filter_hz", config.filter_hz)
      .value("gravity_pseudo_measurement", config.gravity)
      .value("first_estimate_jacobians", config.first_estimate_jacobians);
  json.begin_object("rmse");
  write_block(json, "position_m", s.position, true);
  write_block(json, "velocity_mps", s.velocity, true);
  write_block(json, "attitude_rad", s.attitude, true);
  write_block(json, "velocity_yaw_aligned_mps", s.velocity_yaw_aligned, true);
  json.end_object();
  json.begin_object("within_3sigma");
  write_block(json, "position", s.position, false);
  write_block(json, "velocity", s.velocity, false);
  write_block(json, "attitude", s.attitude, false);
  json.end_object();
  json.begin_object("nees")
      .value("position", s.position.nees_mean())
      .value("velocity", s.velocity.nees_mean())
      .value("attitude", s.attitude.nees_mean())
      .end_object();
  json.begin_object("nees_per_axis")
      .array("position", to_vector(s.position.axis_nees()))
      .array("velocity", to_vector(s.velocity.axis_nees()))
      .array("attitude", to_vector(s.attitude.axis_nees()))
      .end_object();
  json.value("max_slots", r.max_slots).value("samples", s.position.count()).value("wall_s", r.wall_s);
  json.value("filter_heap_allocations", static_cast<unsigned long long>(r.filter_allocations));
  write_counters_json(json, r.counters, r.rejections);
  json.end_object();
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
