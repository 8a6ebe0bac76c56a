// The Whetstone floating-point benchmark (Curnow & Wichmann 1976; the
// modules and loop weights of the widespread C translation whetstone.c), the
// FPU part of the thesis' latency load (Paper 3 §3.2, footnote 11).
#pragma once

#include <cstdint>

namespace navbox::latency {

struct WhetstoneResult {
  double checksum = 0;  ///< sum of the modules' final values, so the work cannot be optimized away
};

/// Runs the modules (module 5 is omitted, as in the original) with the
/// original loop counts scaled by `loops` (loops = 10 is one pass of the
/// classic "1 million Whetstone instructions").
WhetstoneResult run_whetstone(std::int64_t loops);

}  // namespace navbox::latency
