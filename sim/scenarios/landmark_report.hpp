// JSON, console summary and the series of the figure (Paper 4 Figs. 1-2,
// sim/plots/plot_landmark.py) of landmark flights.
#pragma once

#include <string>

#include "sim/scenarios/hourly_trend.hpp"
#include "sim/scenarios/json_report.hpp"
#include "sim/scenarios/leg_peaks.hpp"
#include "sim/scenarios/landmark_scenario.hpp"
#include "sim/scenarios/report_figure.hpp"

namespace navbox::sim {

/// The trend of the per-hour position 3-sigma maxima over the complete hours.
Trend position_trend(const LandmarkResult& r);
/// Whether the leg peaks of the two halves come from one distribution.
KsTest leg_peaks_ks(const LandmarkResult& r);
JsonReport landmark_json(const LandmarkConfig& config, const LandmarkResult& r);
void print_landmark_summary(const LandmarkResult& r);
/// Writes the 1 Hz series (*_series.csv) and the zoom window (*_zoom.csv)
/// beside the figure's JSON; returns the report's "plot" object naming them.
JsonReport write_landmark_series(const ReportFigure& figure, const LandmarkConfig& config,
                                 const LandmarkResult& r);

}  // namespace navbox::sim
