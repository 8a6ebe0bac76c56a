// The navbox-sim subcommands. Each adds itself, with its options, to the
// program's command line and returns what runs it once the line is parsed.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace navbox::sim {

struct Command {
  CLI::App* app = nullptr;         ///< the subcommand on the command line
  std::function<int()> run;        ///< runs it; returns the process exit status
};

Command add_flight_command(CLI::App& program);
Command add_montecarlo_command(CLI::App& program);
Command add_lr24h_command(CLI::App& program);
Command add_precision_command(CLI::App& program);
Command add_fly_command(CLI::App& program);

}  // namespace navbox::sim
