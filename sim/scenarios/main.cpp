// navbox-sim: the LR-INS estimation scenarios and the closed-loop missions of the
// thesis in virtual time.
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/scenarios/commands.hpp"

namespace {

constexpr const char* kDescription =
    "navbox-sim flies the LR-INS scenarios of the thesis in virtual time: the 300 s flight with a "
    "keyframe delta-pose sensor (Paper 3), its Monte Carlo grid over sensor rate and delay, the "
    "landmark flight with reference switching over hours (Paper 4), that flight with four filter "
    "implementations, and closed-loop missions flown on the LR-INS estimate by a simulated "
    "quadrotor. Progress goes to stderr, the summary to stdout; --json FILE writes the report, "
    "--plot FILE.png its figure (matplotlib, from the report and CSV series beside it) and --tum PREFIX "
    "the trajectories in TUM format.";

/// "navbox-sim" or "navbox-sim lr24h": where the user asks for the options.
std::string command_path(const CLI::App& program) {
  std::string path = program.get_name();
  for (const CLI::App* sub : program.get_subcommands()) path += " " + sub->get_name();
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App program(kDescription, "navbox-sim");
  program.option_defaults()->always_capture_default();
  program.require_subcommand(1);
  const std::vector<navbox::sim::Command> commands = {
      navbox::sim::add_flight_command(program), navbox::sim::add_montecarlo_command(program),
      navbox::sim::add_lr24h_command(program), navbox::sim::add_precision_command(program),
      navbox::sim::add_fly_command(program)};
  try {
    program.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return program.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\nRun '%s --help' for the commands and options.\n", command_path(program).c_str(),
                 e.what(), command_path(program).c_str());
    return 2;
  }
  const std::string name = command_path(program);
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    return 2;  // unreachable: require_subcommand(1)
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\nRun '%s --help' for the options.\n", name.c_str(), e.what(), name.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return 1;
  }
}
