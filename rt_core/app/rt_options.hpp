// Command line of navbox-rt.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace navbox::app {

struct RtOptions {
  std::string board_dir;
  double duration_s = 0.0;  ///< 0: until SIGINT/SIGTERM or the end of the simulated flight
  bool best_effort = false; ///< run without SCHED_FIFO / mlockall, with a warning
  std::uint64_t seed = 1;   ///< pc-sim: the simulated world's seed
  double from_s = 16.0;     ///< pc-sim: where in the thesis flight to start (16: after the flip)
  std::string mission;      ///< pc-sim: a mission flown closed loop instead of the thesis flight
  std::string json_file;
  bool quiet = false;       ///< no health line
  std::optional<std::uint32_t> domain_id;  ///< overrides the board's DDS domain
  bool loopback = false;    ///< DDS on loopback only with unicast discovery (tests, one machine)
};

/// Parses argv; on --help prints usage and returns nullopt with exit_code 0,
/// on an error prints it and the usage hint and returns nullopt with 2.
std::optional<RtOptions> parse_rt_options(int argc, char** argv, int& exit_code);

}  // namespace navbox::app
