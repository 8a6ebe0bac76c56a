// Summary table, JSON and the series of the figure of `navbox-sim fly` runs.
#pragma once

#include <filesystem>
#include <string>

#include "sim/scenarios/closed_loop_flight.hpp"
#include "sim/scenarios/json_report.hpp"

namespace navbox::sim {

/// One run as a JSON object (the mission's figures first).
JsonReport fly_json(const FlyConfig& config, const FlyResult& r);
void print_fly_summary(const FlyConfig& config, const FlyResult& r);
/// The figure (sim/plots/plot_fly.py) shows truth, estimate and reference,
/// tracking and estimate error and the state-machine timeline.
/// Writes the series of the figure (FlyConfig::record, the control rate) to
/// `csv`; returns the report's "plot" object naming it, with the state names.
JsonReport write_fly_series(const std::filesystem::path& csv, const FlyResult& r);

}  // namespace navbox::sim
