// Command line of navbox-rt (CLI11), shared by its simulation build
// navbox-rt-sim, which adds the simulated world's options.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace navbox::app {

struct RtOptions {
  std::string board_dir;
  double duration_s = 0.0;  ///< 0: until SIGINT/SIGTERM or the end of the simulated flight
  bool best_effort = false; ///< run without SCHED_FIFO / mlockall, with a warning
  std::string json_file;
  bool quiet = false;       ///< no health line
  std::optional<std::uint32_t> domain_id;  ///< overrides the board's DDS domain
  bool loopback = false;    ///< DDS on loopback only with unicast discovery (tests, one machine)
};

/// The options of every RT board on app, stored into o.
void add_rt_options(CLI::App& app, RtOptions& o);

/// Parses argv into app's options. Returns nullopt to go on, or the exit
/// status: 0 after --help, 2 after a bad command line (with CLI11's message
/// and a pointer to --help).
[[nodiscard]] std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

}  // namespace navbox::app
