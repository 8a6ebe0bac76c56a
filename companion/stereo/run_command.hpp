// navbox-stereo run: the stereo daemon. Takes frame pairs from a source (a
// recorded EuRoC sequence), rectifies them, matches them behind the
// FPGA-host boundary and publishes the rectified left image, its disparity
// and, every Nth pair, its depth over Cyclone DDS (daemon/stereo_loop.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

struct RunCommandOptions {
  std::vector<std::string> source;  ///< {"euroc", DIR} or {"sim"}
  std::string calibration_path;     ///< "" : the EuRoC folder's cam0/cam1 sensor.yaml
  std::string backend = "cpu";
  std::string accelerator_path;  ///< --backend offload: "" : navbox-stereo-accel beside this program
  int disparities = 128;
  std::string simd = "auto";
  SgmOptions sgm{.threads = 2};
  double alpha = 0.0;  ///< rectification free scaling
  std::string png_dir;
  std::string json_path;
  double rate_hz = 0.0;  ///< 0: the recording's own rate
  bool as_fast_as_possible = false;
  int depth_every = 5;
  std::uint32_t domain_id = 0;
  bool loopback = false;
  double progress_period_s = 1.0;
  double wait_for_reader_s = 0.0;  ///< before the first pair
  std::uint64_t max_pairs = 0;     ///< 0: until the source ends
};

/// Adds the "run" subcommand to app; its options land in options.
CLI::App* add_run_command(CLI::App& app, RunCommandOptions& options);

/// Runs the daemon until the source ends or SIGINT/SIGTERM. 0 after a clean
/// end or stop; 2 with a message on stderr when it cannot start (bad
/// command line, dataset, calibration, backend); 1 when DDS cannot start or
/// the report cannot be written.
int run_run_command(const RunCommandOptions& options);

}  // namespace navbox::stereo
