#include "sim/scenarios/landmark_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/plots/csv_columns.hpp"
#include "sim/scenarios/flight_report.hpp"

namespace navbox::sim {

Trend position_trend(const LandmarkResult& r) {
  std::vector<double> position;
  for (const HalfMaxima& m : r.hourly) position.push_back(m.position_3sigma_m);
  return hourly_trend(position, int(std::floor(r.sim_hours + 1e-9)));
}

KsTest leg_peaks_ks(const LandmarkResult& r) { return ks_two_sample(r.leg_peaks_m[0], r.leg_peaks_m[1]); }

JsonReport landmark_json(const LandmarkConfig& config, const LandmarkResult& r) {
  JsonReport report = {{"scenario", "lr24h"},
                       {"seed", config.seed},
                       {"sim_hours", r.sim_hours},
                       {"wall_s", r.wall_s},
                       {"switches", r.counters.switches},
                       {"targets_reached", r.targets_reached},
                       {"switch_rotation", estimation::rotation_name(config.rotation)},
                       {"gravity_pseudo_measurement", config.gravity},
                       {"first_estimate_jacobians", config.first_estimate_jacobians}};
  report["nees"] = {{"position", r.stats.position.nees_mean()},
                    {"velocity", r.stats.velocity.nees_mean()},
                    {"attitude", r.stats.attitude.nees_mean()}};
  const char* names[2] = {"first_half", "second_half"};
  JsonReport max_3sigma = JsonReport::object();
  for (std::size_t h = 0; h < 2; ++h) {
    max_3sigma[names[h]] = {{"position_m", r.halves[h].position_3sigma_m}, {"yaw_rad", r.halves[h].yaw_3sigma_rad}};
  }
  std::vector<double> position, yaw;
  for (const HalfMaxima& m : r.hourly) {
    position.push_back(m.position_3sigma_m);
    yaw.push_back(m.yaw_3sigma_rad);
  }
  max_3sigma["per_hour"] = {{"position_m", position}, {"yaw_rad", yaw}};
  const Trend trend = position_trend(r);
  max_3sigma["per_hour_trend_position"] = {{"slope_m_per_h", trend.slope_per_h},
                                           {"sigma_m_per_h", trend.sigma_per_h},
                                           {"hours", trend.samples}};
  report["max_3sigma"] = max_3sigma;
  JsonReport leg_peaks = JsonReport::object();
  for (std::size_t h = 0; h < 2; ++h) {
    const PeakSpread s = peak_spread(r.leg_peaks_m[h]);
    leg_peaks[names[h]] = {{"legs", s.legs}, {"median_m", s.median_m}, {"sd_m", s.sd_m}, {"max_m", s.max_m}};
  }
  const KsTest ks = leg_peaks_ks(r);
  leg_peaks["ks_d"] = ks.d;
  leg_peaks["ks_p"] = ks.p;
  report["leg_peaks_3sigma_position"] = leg_peaks;
  report["rmse"] = {{"position_m", r.stats.position.rmse_norm()},
                    {"velocity_mps", r.stats.velocity.rmse_norm()},
                    {"attitude_rad", r.stats.attitude.rmse_norm()}};
  report["within_3sigma"] = {{"position", r.stats.position.within_3sigma()},
                             {"velocity", r.stats.velocity.within_3sigma()},
                             {"attitude", r.stats.attitude.within_3sigma()}};
  report["psd_violations"] = r.psd_violations;
  report["diverged"] = r.diverged;
  report["max_slots"] = r.max_slots;
  report["filter_heap_allocations"] = r.filter_allocations;
  add_counters_json(report, r.counters, r.rejections);
  return report;
}

void print_landmark_summary(const LandmarkResult& r) {
  std::printf("landmark flight: %.2f h sim in %.1f s wall, %llu switches, %llu targets reached\n",
              r.sim_hours, r.wall_s, static_cast<unsigned long long>(r.counters.switches),
              static_cast<unsigned long long>(r.targets_reached));
  std::printf("  NEES (per dof)  position %.3f  velocity %.3f  attitude %.3f\n",
              r.stats.position.nees_mean(), r.stats.velocity.nees_mean(), r.stats.attitude.nees_mean());
  std::printf("  max 3 sigma     first half: %.3f m, %.4f rad yaw   second half: %.3f m, %.4f rad yaw\n",
              r.halves[0].position_3sigma_m, r.halves[0].yaw_3sigma_rad, r.halves[1].position_3sigma_m,
              r.halves[1].yaw_3sigma_rad);
  if (r.hourly.size() > 1) {
    double lo = 1e300, hi = 0.0;
    for (const HalfMaxima& m : r.hourly) {
      lo = std::min(lo, m.position_3sigma_m);
      hi = std::max(hi, m.position_3sigma_m);
    }
    std::printf("  max 3 sigma per hour: position %.4f .. %.4f m over %zu hours", lo, hi, r.hourly.size());
    const Trend trend = position_trend(r);
    if (trend.samples >= 3) {
      std::printf(", trend %+.2f +- %.2f um/h (1 sigma)", 1e6 * trend.slope_per_h, 1e6 * trend.sigma_per_h);
    }
    std::printf("\n");
  }
  const PeakSpread first = peak_spread(r.leg_peaks_m[0]), second = peak_spread(r.leg_peaks_m[1]);
  if (first.legs > 0 && second.legs > 0) {
    const KsTest ks = leg_peaks_ks(r);
    std::printf("  leg peaks 3 sigma first half: %d legs, median %.5f m, sd %.5f m   second half: %d legs, "
                "median %.5f m, sd %.5f m   same distribution? KS D %.4f, p %.3f\n",
                first.legs, first.median_m, first.sd_m, second.legs, second.median_m, second.sd_m, ks.d, ks.p);
  }
  std::printf("  RMSE            position %.4f m  velocity %.4f m/s  attitude %.4f rad\n",
              r.stats.position.rmse_norm(), r.stats.velocity.rmse_norm(), r.stats.attitude.rmse_norm());
  std::printf("  PRFs augmented %llu, PRF updates %llu (+ %llu of the reference landmark), psd violations %llu, "
              "diverged %s, rejections %llu\n",
              static_cast<unsigned long long>(r.counters.prfs_augmented),
              static_cast<unsigned long long>(r.counters.prf_updates),
              static_cast<unsigned long long>(r.counters.reference_prf_updates),
              static_cast<unsigned long long>(r.psd_violations), r.diverged ? "yes" : "no",
              static_cast<unsigned long long>(r.rejections.total()));
}

JsonReport write_landmark_series(const ReportFigure& figure, const LandmarkConfig& config,
                                 const LandmarkResult& r) {
  const LandmarkSeries& s = r.series;
  const std::filesystem::path series = figure.beside_json("_series.csv"), zoom = figure.beside_json("_zoom.csv");
  plots::write_csv_columns(series, {{"t_h", s.t_h},
                                    {"e_px_m", s.e_px},
                                    {"s3_px_m", s.s3_px},
                                    {"e_yaw_rad", s.e_yaw},
                                    {"s3_yaw_rad", s.s3_yaw},
                                    {"nees_position", s.nees_p},
                                    {"nees_velocity", s.nees_v},
                                    {"nees_attitude", s.nees_att}});
  plots::write_csv_columns(zoom, {{"t_s", s.zoom_t_s},
                                  {"e_px_m", s.zoom_e_px},
                                  {"s3_px_m", s.zoom_s3_px},
                                  {"e_yaw_rad", s.zoom_e_yaw},
                                  {"s3_yaw_rad", s.zoom_s3_yaw}});
  return {{"series_csv", series.filename().string()},
          {"zoom_csv", zoom.filename().string()},
          {"zoom_start_h", config.zoom_start_h},
          {"zoom_length_s", config.zoom_length_s},
          {"zoom_augment_t_s", s.zoom_augment_t_s},
          {"zoom_switch_t_s", s.zoom_switch_t_s}};
}

}  // namespace navbox::sim
