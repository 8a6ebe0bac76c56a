// navbox-board-check: reads board folders, prints each parsed board or every
// error found in it. Exit status 0 when all boards are valid, 2 when any has
// errors, 1 for a wrong command line.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "hal/board/board.hpp"

namespace {

constexpr const char* kDescription =
    "Reads <board dir>/board.toml (e.g. boards/pc-sim) and checks it: TOML syntax, known\n"
    "sections and keys, types and units, and the board's consistency (thread\n"
    "priorities imu > trigger > filter > control, CPUs, stacks, periods, IMU limits,\n"
    "toolchain file). Prints the parsed board, or every error as\n"
    "file:line:column: message.";

constexpr const char* kFooter =
    "Exit status: 0 all boards valid, 2 errors found, 1 bad command line.\n"
    "The format is described in boards/README.md.";

struct Options {
  bool host = false;
  bool quiet = false;
  std::vector<std::string> dirs;
};

/// Checks one board folder; prints the board (unless quiet) and its errors. True if valid.
bool check_board(const std::string& dir, const Options& options, int online_cpus) {
  auto result = navbox::board::load_board(std::filesystem::path(dir));
  std::vector<navbox::board::BoardError> errors;
  if (auto* board = std::get_if<navbox::board::BoardConfig>(&result)) {
    if (options.host) errors = navbox::board::check_against_host(*board, online_cpus);
    if (!options.quiet) std::fputs(navbox::board::describe(*board).c_str(), stdout);
  } else {
    errors = std::get<std::vector<navbox::board::BoardError>>(std::move(result));
  }
  for (const auto& e : errors) std::fprintf(stderr, "%s\n", navbox::board::format(e).c_str());
  if (!errors.empty()) {
    std::fprintf(stderr, "%s: %zu error(s)\n", dir.c_str(), errors.size());
    return false;
  }
  if (!options.quiet) std::printf("%s: ok\n", dir.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app(kDescription, "navbox-board-check");
  app.get_formatter()->label("Usage", "usage");
  app.footer(kFooter);
  app.add_flag("--host", options.host,
               "also check the board against this machine (online and isolated CPUs,\n"
               "architecture, SPI/GPIO device nodes, CAN and network interfaces);\n"
               "run it on the board itself");
  app.add_flag("--quiet", options.quiet, "print errors only");
  app.add_option("board-dir", options.dirs, "board folders, e.g. boards/pc-sim")
      ->required()
      ->type_name("DIR");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    (void)app.exit(error);
    return 1;
  }

  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  const int online_cpus = online > 0 ? static_cast<int>(online) : 1;
  bool all_valid = true;
  for (const std::string& dir : options.dirs) all_valid &= check_board(dir, options, online_cpus);
  return all_valid ? 0 : 2;
}
