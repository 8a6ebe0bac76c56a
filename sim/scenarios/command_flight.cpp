#include <cstdio>
#include <stdexcept>

#include "sim/scenarios/cli_args.hpp"
#include "sim/scenarios/commands.hpp"
#include "sim/scenarios/flight_report.hpp"

namespace navbox::sim {

int command_flight(int argc, char** argv) {
  const CliArgs args(argc, argv, 2, {"f", "delay", "seed", "duration", "filter-hz", "json", "plot"},
                     {"no-gravity", "no-fej"});
  FlightConfig c;
  c.f_hz = args.number("f", c.f_hz);
  c.delay_s = args.number("delay", c.delay_s);
  c.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  c.duration_s = args.number("duration", c.duration_s);
  c.filter_hz = args.number("filter-hz", c.filter_hz);
  c.gravity = !args.has("no-gravity");
  c.first_estimate_jacobians = !args.has("no-fej");
  c.record = args.has("plot");
  if (!(c.f_hz > 0.0 && c.f_hz < 100.0)) throw std::invalid_argument("--f must be in (0, 100) Hz");
  if (!(c.delay_s >= 0.0 && c.delay_s < 0.4)) {
    throw std::invalid_argument("--delay must be in [0, 0.4) s (clones are held 0.5 s)");
  }
  if (!(c.duration_s > 1.0 && c.duration_s <= 300.0)) {
    throw std::invalid_argument("--duration must be in (1, 300] s (the thesis flight is 300 s)");
  }
  if (!(c.filter_hz >= 10.0 && c.filter_hz <= 1000.0)) {
    throw std::invalid_argument("--filter-hz must be in [10, 1000]");
  }
  std::fprintf(stderr, "flying %.0f s of the thesis trajectory...\n", c.duration_s);
  const FlightResult r = run_flight(c);
  print_flight_summary(c, r);
  if (args.has("json")) {
    JsonWriter json;
    write_flight_json(json, c, r);
    if (!json.save(args.text("json"))) {
      throw std::runtime_error("cannot write " + args.text("json") + " (does its folder exist?)");
    }
  }
  if (args.has("plot")) save_flight_plot(args.text("plot"), c, r);
  return 0;
}

}  // namespace navbox::sim
