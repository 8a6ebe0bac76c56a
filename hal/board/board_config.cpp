// Accessors of BoardConfig and the names of its enumerations (the words used
// in board files).
#include "hal/board/board_config.hpp"

#include <stdexcept>

namespace navbox::board {
namespace {
std::string source_key(std::string_view section, std::string_view key) {
  std::string k(section);
  k += '|';
  k += key;
  return k;
}
}  // namespace

void SourceMap::set(std::string_view section, std::string_view key, SourcePosition at) {
  positions_[source_key(section, key)] = at;
}

SourcePosition SourceMap::position(std::string_view section, std::string_view key) const {
  if (!key.empty()) {
    if (const auto it = positions_.find(source_key(section, key)); it != positions_.end())
      return it->second;
  }
  if (const auto it = positions_.find(source_key(section, {})); it != positions_.end())
    return it->second;
  return {};
}

const ThreadConfig* BoardConfig::find_thread(std::string_view thread_name) const {
  for (const ThreadConfig& t : threads) {
    if (t.name == thread_name) return &t;
  }
  return nullptr;
}

const ThreadConfig& BoardConfig::thread(std::string_view thread_name) const {
  if (const ThreadConfig* t = find_thread(thread_name)) return *t;
  throw std::out_of_range("board '" + name + "' defines no [thread." + std::string(thread_name) +
                          "]");
}

double BoardConfig::filter_hz() const {
  if (!filter) return 0.0;
  const ThreadConfig* t = find_thread(filter->thread);
  return t && t->period_s > 0.0 ? 1.0 / t->period_s : 0.0;
}

std::string_view to_string(Role v) { return v == Role::kRt ? "rt" : "companion"; }
std::string_view to_string(Arch v) {
  switch (v) {
    case Arch::kX86_64:
      return "x86_64";
    case Arch::kArmhf:
      return "armhf";
    case Arch::kAarch64:
      return "aarch64";
  }
  return "?";
}
std::string_view to_string(HalPort v) { return v == HalPort::kLinux ? "linux" : "mock"; }
std::string_view to_string(ImuModel v) {
  return v == ImuModel::kAdis16407 ? "adis16407" : "adis16470";
}
std::string_view to_string(SampleClock v) {
  return v == SampleClock::kInternal ? "internal" : "external";
}
std::string_view to_string(TriggerEdge v) {
  switch (v) {
    case TriggerEdge::kRising:
      return "rising";
    case TriggerEdge::kFalling:
      return "falling";
    case TriggerEdge::kBoth:
      return "both";
  }
  return "?";
}
std::string_view to_string(FilterScalar v) {
  return v == FilterScalar::kDouble ? "double" : "float";
}

}  // namespace navbox::board
