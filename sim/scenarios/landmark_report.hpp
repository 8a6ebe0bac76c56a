// JSON, console summary and figure (Paper 4 Figs. 1-2) of landmark flights.
#pragma once

#include <string>

#include "sim/scenarios/hourly_trend.hpp"
#include "sim/scenarios/json_report.hpp"
#include "sim/scenarios/leg_peaks.hpp"
#include "sim/scenarios/landmark_scenario.hpp"

namespace navbox::sim {

/// The trend of the per-hour position 3-sigma maxima over the complete hours.
Trend position_trend(const LandmarkResult& r);
/// Whether the leg peaks of the two halves come from one distribution.
KsTest leg_peaks_ks(const LandmarkResult& r);
JsonReport landmark_json(const LandmarkConfig& config, const LandmarkResult& r);
void print_landmark_summary(const LandmarkResult& r);
void save_landmark_plot(const std::string& path, const LandmarkConfig& config, const LandmarkResult& r);

}  // namespace navbox::sim
