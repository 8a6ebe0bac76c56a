// JSON summary, console table and figure (Paper 3 Figs. 13-14) of a flight.
#pragma once

#include <string>

#include "sim/scenarios/flight_scenario.hpp"
#include "sim/scenarios/json_writer.hpp"

namespace navbox::sim {

void write_flight_json(JsonWriter& json, const FlightConfig& config, const FlightResult& r);
void print_flight_summary(const FlightConfig& config, const FlightResult& r);
/// Throws std::runtime_error if the file cannot be written.
void save_flight_plot(const std::string& path, const FlightConfig& config, const FlightResult& r);
void write_counters_json(JsonWriter& json, const estimation::LrInsCounters& c,
                         const estimation::RejectionCounters& rej);

}  // namespace navbox::sim
