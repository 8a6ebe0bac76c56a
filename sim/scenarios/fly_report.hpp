// Summary table, JSON and figure of `navbox-sim fly` runs.
#pragma once

#include <string>

#include "sim/scenarios/closed_loop_flight.hpp"
#include "sim/scenarios/json_report.hpp"

namespace navbox::sim {

/// One run as a JSON object (the mission's figures first).
JsonReport fly_json(const FlyConfig& config, const FlyResult& r);
void print_fly_summary(const FlyConfig& config, const FlyResult& r);
/// Truth, estimate and reference; tracking and estimate error; the
/// state-machine timeline. Throws std::runtime_error if it cannot be written.
void save_fly_plot(const std::string& path, const FlyConfig& config, const FlyResult& r);

}  // namespace navbox::sim
