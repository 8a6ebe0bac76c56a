// The faults a simulated ADIS chip is told to show: a set of its fault enum.
#pragma once

#include <cstdint>

namespace navbox::sim {

template <typename Fault>
class FaultSet {
 public:
  void inject(Fault f) { bits_ |= bit(f); }
  void clear(Fault f) { bits_ &= ~bit(f); }
  void clear_all() { bits_ = 0; }
  [[nodiscard]] bool active(Fault f) const { return (bits_ & bit(f)) != 0; }

 private:
  static std::uint32_t bit(Fault f) { return 1u << static_cast<unsigned>(f); }
  std::uint32_t bits_ = 0;
};

}  // namespace navbox::sim
