// Faults the simulated ADIS16470 can be told to show (Adis16470Model::inject),
// each the way a real chip or bus shows it at the SPI pins.
#pragma once

#include <cstdint>

namespace navbox::sim {

enum class Adis16470Fault : std::uint8_t {
  kMisoGarbage,       ///< every byte on MISO is random (broken wire, crosstalk)
  kBitFlip,           ///< one bit of X_ACCL_OUT flips on its way back in every burst
  kSensorFailure,     ///< DIAG_STAT sensor failure (bit 5): the self test fails
  kDataPathOverrun,   ///< DIAG_STAT data path overrun (bit 1)
  kClockError,        ///< DIAG_STAT clock error (bit 7)
  kSpiErrorFlag,      ///< DIAG_STAT SPI communication error (bit 3)
  kStaleData,         ///< the chip stops sampling: DATA_CNTR stops, values repeat, no data ready
  kStuckAtValue,      ///< samples keep coming (DATA_CNTR counts) but the values freeze
  kAbsentAllOnes,     ///< no chip, MISO pulled up: every byte reads 0xFF
  kAbsentAllZeros,    ///< no chip, MISO pulled down: every byte reads 0x00
  kWrongProductId,    ///< another part answers: PROD_ID reads Options::other_product_id
};
inline constexpr int kAdis16470FaultCount = 11;

[[nodiscard]] constexpr const char* describe(Adis16470Fault f) {
  switch (f) {
    case Adis16470Fault::kMisoGarbage:
      return "MISO garbage";
    case Adis16470Fault::kBitFlip:
      return "bit flip in a burst word";
    case Adis16470Fault::kSensorFailure:
      return "sensor failure flag";
    case Adis16470Fault::kDataPathOverrun:
      return "data path overrun flag";
    case Adis16470Fault::kClockError:
      return "clock error flag";
    case Adis16470Fault::kSpiErrorFlag:
      return "SPI error flag";
    case Adis16470Fault::kStaleData:
      return "stale data";
    case Adis16470Fault::kStuckAtValue:
      return "stuck-at value";
    case Adis16470Fault::kAbsentAllOnes:
      return "absent (MISO all ones)";
    case Adis16470Fault::kAbsentAllZeros:
      return "absent (MISO all zeros)";
    case Adis16470Fault::kWrongProductId:
      return "wrong product id";
  }
  return "unknown";
}

}  // namespace navbox::sim
