// Faults the simulated ADIS16407 can be told to show (Adis16407Model::inject),
// each the way a real chip or bus shows it at the SPI pins.
#pragma once

#include <cstdint>

namespace navbox::sim {

enum class Adis16407Fault : std::uint8_t {
  kMisoGarbage,      ///< every byte on MISO is random (broken wire, crosstalk)
  kSelfTestFailure,  ///< DIAG_STAT self-test error + X gyro failure set, self test fails
  kOverrange,        ///< DIAG_STAT sensor-overrange bit set
  kStaleData,        ///< the chip stops sampling: ND stays 0, values repeat, no data ready
  kStuckAtValue,     ///< samples keep coming (ND = 1) but the values freeze
  kAbsentAllOnes,    ///< no chip, MISO pulled up: every byte reads 0xFF
  kAbsentAllZeros,   ///< no chip, MISO pulled down: every byte reads 0x00
  kWrongProductId,   ///< another part answers: PROD_ID reads Options::other_product_id
  kSpiErrorFlag,     ///< DIAG_STAT SPI communication failure bit set
};
inline constexpr int kAdis16407FaultCount = 9;

[[nodiscard]] constexpr const char* describe(Adis16407Fault f) {
  switch (f) {
    case Adis16407Fault::kMisoGarbage:
      return "MISO garbage";
    case Adis16407Fault::kSelfTestFailure:
      return "self-test failure";
    case Adis16407Fault::kOverrange:
      return "overrange flag";
    case Adis16407Fault::kStaleData:
      return "stale data";
    case Adis16407Fault::kStuckAtValue:
      return "stuck-at value";
    case Adis16407Fault::kAbsentAllOnes:
      return "absent (MISO all ones)";
    case Adis16407Fault::kAbsentAllZeros:
      return "absent (MISO all zeros)";
    case Adis16407Fault::kWrongProductId:
      return "wrong product id";
    case Adis16407Fault::kSpiErrorFlag:
      return "SPI error flag";
  }
  return "unknown";
}

}  // namespace navbox::sim
