// Command line of navbox-vo (CLI11): what it parses into, and its help text.
#pragma once

#include <cstdint>
#include <string>

#include "sim/world/keyframe_vo_sensor.hpp"

namespace navbox::vo {

enum class VoSource : std::uint8_t { kSim, kCamera };

struct VoOptions {
  VoSource source = VoSource::kSim;
  std::uint32_t domain_id = 0;
  bool loopback = false;             ///< loopback-only Cyclone config (single machine)
  std::uint32_t line = 0;            ///< trigger line of the camera
  double expected_trigger_hz = 9.5;  ///< --f: informational, compared with the measured rate
  double stats_period_s = 1.0;
  std::uint64_t seed = 1;
  sim::KeyframeVoOptions sensor{};
  bool help = false;
};

/// Parse argv. On failure returns false and sets error to CLI11's message and
/// what to run for help. --help sets out.help and returns true.
bool parse_vo_options(int argc, const char* const* argv, VoOptions& out, std::string& error);

/// The --help text.
std::string vo_help();

}  // namespace navbox::vo
