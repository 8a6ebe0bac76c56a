// JSON summary, console table and the series of the figure (Paper 3
// Figs. 13-14, sim/plots/plot_flight.py) of a flight.
#pragma once

#include <filesystem>
#include <string>

#include "sim/scenarios/flight_scenario.hpp"
#include "sim/scenarios/json_report.hpp"

namespace navbox::sim {

JsonReport flight_json(const FlightConfig& config, const FlightResult& r);
void print_flight_summary(const FlightConfig& config, const FlightResult& r);
/// The series of the figure (FlightConfig::record): one column per quantity
/// and axis, at the filter rate. Throws std::runtime_error if it cannot be written.
void write_flight_series(const std::filesystem::path& csv, const FlightResult& r);
/// Adds "counters" and "rejections" (the non-zero ones) to `report`.
void add_counters_json(JsonReport& report, const estimation::LrInsCounters& c,
                       const estimation::RejectionCounters& rej);

}  // namespace navbox::sim
