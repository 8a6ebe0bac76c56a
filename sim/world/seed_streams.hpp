// Independent, reproducible random streams from one run seed: every sensor
// and every random part of a flight draws from its own std::mt19937_64 seeded
// with derive_seed(run_seed, stream), so adding a sensor or changing how many
// numbers one part draws does not change what the others see.
#pragma once

#include <cstdint>

namespace navbox::sim {

/// splitmix64 finalizer of (seed, stream): well-mixed 64-bit seeds.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Stream numbers used inside navbox::sim; sensors take seeds from the caller.
enum class SeedStream : std::uint64_t {
  kRandomFastReference = 1,
  kLandmarkLayout = 2,
  kLandmarkChoice = 3,
};

constexpr std::uint64_t derive_seed(std::uint64_t seed, SeedStream stream) {
  return derive_seed(seed, static_cast<std::uint64_t>(stream));
}

}  // namespace navbox::sim
