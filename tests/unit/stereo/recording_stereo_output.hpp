// Test only: a StereoOutput that keeps the trigger_seq and density of every
// result handed to it, and can refuse on command.
#pragma once

#include <cstdint>
#include <vector>

#include "companion/stereo/daemon/stereo_output.hpp"

namespace navbox::stereo::test {

class RecordingStereoOutput final : public StereoOutput {
 public:
  bool publish(const StereoResult& r) override {
    trigger_seq.push_back(r.trigger_seq);
    density_percent.push_back(r.density_percent);
    return !refuse;
  }
  [[nodiscard]] const char* name() const override { return "recording"; }

  std::vector<std::uint64_t> trigger_seq;
  std::vector<double> density_percent;
  bool refuse = false;
};

}  // namespace navbox::stereo::test
