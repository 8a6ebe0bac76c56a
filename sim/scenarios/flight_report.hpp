// JSON summary, console table and figure (Paper 3 Figs. 13-14) of a flight.
#pragma once

#include <string>

#include "sim/scenarios/flight_scenario.hpp"
#include "sim/scenarios/json_report.hpp"

namespace navbox::sim {

JsonReport flight_json(const FlightConfig& config, const FlightResult& r);
void print_flight_summary(const FlightConfig& config, const FlightResult& r);
/// Throws std::runtime_error if the file cannot be written.
void save_flight_plot(const std::string& path, const FlightConfig& config, const FlightResult& r);
/// Adds "counters" and "rejections" (the non-zero ones) to `report`.
void add_counters_json(JsonReport& report, const estimation::LrInsCounters& c,
                       const estimation::RejectionCounters& rej);

}  // namespace navbox::sim
