// navbox-board-check: reads board folders and the vehicle file each RT board
// names, prints each parsed board and its vehicle or every error found in
// them. A vehicle file (a .toml other than board.toml) or a folder of vehicle
// files (boards/vehicles/) is checked as a vehicle. Exit status 0 when all are
// valid, 2 when any has errors, 1 for a wrong command line.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/board/board.hpp"
#include "hal/board/board_file.hpp"
#include "rt_core/control/vehicle_file.hpp"

namespace {

constexpr const char* kDescription =
    "Reads <board dir>/board.toml (e.g. boards/pc-sim) and checks it: TOML syntax, known\n"
    "sections and keys, types and units, and the board's consistency (thread\n"
    "priorities imu > trigger > filter > control, CPUs, stacks, periods, IMU limits,\n"
    "toolchain file), and the vehicle file the board names (every tunable of the\n"
    "flight control, its types and ranges). A vehicle file, or a folder of them\n"
    "(boards/vehicles/), is checked alone. Prints the parsed board and vehicle, or\n"
    "every error as file:line:column: message.";

constexpr const char* kFooter =
    "Exit status: 0 all boards valid, 2 errors found, 1 bad command line.\n"
    "The format is described in boards/README.md.";

struct Options {
  bool host = false;
  bool quiet = false;
  std::vector<std::string> dirs;
};

namespace fs = std::filesystem;

/// Reads a vehicle file; prints its summary (unless quiet); appends its errors.
void check_vehicle(const fs::path& file, const Options& options,
                   std::vector<navbox::board::BoardError>& errors) {
  auto result = navbox::control::load_vehicle(file);
  if (const auto* vehicle = std::get_if<navbox::control::VehicleFile>(&result)) {
    if (!options.quiet) std::printf("  %s\n", navbox::control::summary(*vehicle).c_str());
    return;
  }
  for (auto& e : std::get<std::vector<navbox::board::BoardError>>(result))
    errors.push_back(std::move(e));
}

/// A folder without a board.toml that holds .toml files: vehicle files (boards/vehicles/).
std::vector<fs::path> vehicle_files_of(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::exists(dir / navbox::board::kBoardFileName, ec))
    return files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Checks one board folder, a vehicle file or a folder of vehicle files;
/// prints what it read (unless quiet) and its errors. True if valid.
bool check_board(const std::string& dir, const Options& options, int online_cpus) {
  std::vector<navbox::board::BoardError> errors;
  const fs::path path(dir);
  std::error_code ec;
  const std::vector<fs::path> vehicles = vehicle_files_of(path);
  if (fs::is_regular_file(path, ec) && path.extension() == ".toml" &&
      path.filename() != navbox::board::kBoardFileName) {
    check_vehicle(path, options, errors);
  } else if (!vehicles.empty()) {
    for (const fs::path& file : vehicles) check_vehicle(file, options, errors);
  } else {
    auto result = navbox::board::load_board(path);
    if (auto* board = std::get_if<navbox::board::BoardConfig>(&result)) {
      if (options.host) errors = navbox::board::check_against_host(*board, online_cpus);
      if (!options.quiet) std::fputs(navbox::board::describe(*board).c_str(), stdout);
      if (!board->vehicle_file.empty()) check_vehicle(board->vehicle_file, options, errors);
    } else {
      errors = std::get<std::vector<navbox::board::BoardError>>(std::move(result));
    }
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
  app.add_option("board-dir", options.dirs,
                 "board folders (boards/pc-sim), vehicle files or folders of them\n"
                 "(boards/vehicles/)")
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
