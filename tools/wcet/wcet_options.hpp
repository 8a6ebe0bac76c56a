// Command line of navbox-wcet (CLI11): what it parses into.
#pragma once

#include <cstddef>
#include <string>

namespace navbox::wcet {

/// What navbox-wcet measures and where it writes the results.
struct Config {
  int runs = 100;
  bool is_float = false;
  bool warm = true, cold = true;
  bool cold_split = false;
  int imu_per_cycle = 10;
  std::string json_path, markdown_path;
  int cpu = -1;
  bool fifo = true;
  int fifo_priority = 80;
  std::size_t llc_bytes = 0;
  std::string instructions_from;
  bool callgrind = false;
  std::string callgrind_out = "navbox-wcet.callgrind";
  std::string counts_out;
  std::string exe;
};

/// Parses argv into `c`. Returns -1 when the program is to run, else the exit
/// status: 0 after --help (printed), 2 after a bad command line (CLI11's
/// message and the --help to run, on stderr).
int parse_command_line(int argc, char** argv, Config& c);

}  // namespace navbox::wcet
