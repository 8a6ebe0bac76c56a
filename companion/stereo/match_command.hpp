// navbox-stereo match: the left view's disparity of one rectified pair as a
// Middlebury PFM, optionally timed over repeats with a JSON report.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

struct MatchCommandOptions {
  std::string left_path;
  std::string right_path;
  std::string out_path;
  std::string json_path;
  std::string simd = "auto";
  int disparities = 128;
  int repeat = 1;
  bool no_subpixel = false;
  SgmOptions sgm{.threads = 2};
};

/// Adds the "match" subcommand to app; its options land in options.
CLI::App* add_match_command(CLI::App& app, MatchCommandOptions& options);

/// Runs it: 0 on success, 2 with a message on stderr for bad input.
int run_match_command(MatchCommandOptions options);

}  // namespace navbox::stereo
