// The ADIS16470 registers and scale factors the driver uses (ADIS16470 data
// sheet Rev. C, Tables 8-10 and "Burst Read Function"; cross-checked against
// Linux drivers/iio/imu/adis16475.c, which drives the ADIS16470).
#pragma once

#include <cstdint>

namespace navbox::drivers::adis16470 {

inline constexpr std::uint8_t kDiagStat = 0x02;
inline constexpr std::uint8_t kDataCntr = 0x22;
inline constexpr std::uint8_t kFiltCtrl = 0x5C;
inline constexpr std::uint8_t kMscCtrl = 0x60;
inline constexpr std::uint8_t kDecRate = 0x64;
inline constexpr std::uint8_t kGlobCmd = 0x68;  ///< reading it (command 0x6800) starts the burst
inline constexpr std::uint8_t kFirmRev = 0x6C;
inline constexpr std::uint8_t kProdId = 0x72;
inline constexpr std::uint8_t kSerialNum = 0x74;

inline constexpr std::uint16_t kProductId = 0x4056;  ///< PROD_ID is the part number in decimal

// Burst: DIAG_STAT, X/Y/Z_GYRO_OUT, X/Y/Z_ACCL_OUT, TEMP_OUT, DATA_CNTR,
// checksum = the 16-bit sum of the 18 bytes before it.
inline constexpr int kBurstWords = 10;
inline constexpr int kBurstDiag = 0, kBurstGyroX = 1, kBurstAccelX = 4, kBurstTemp = 7,
                     kBurstDataCntr = 8, kBurstChecksum = 9;

inline constexpr std::uint16_t kMscDataReadyActiveHigh = 1u << 0;
inline constexpr std::uint16_t kMscSyncModeMask = 0x7u << 2;  ///< 000: internal clock
inline constexpr std::uint8_t kGlobSelfTest = 1u << 2;

inline constexpr double kGyroDpsPerLsb = 0.1;     ///< 16-bit two's complement
inline constexpr std::int32_t kGyroRatedLsb = 20000;  ///< ±2000 °/s
inline constexpr double kAccelGPerLsb = 1.25e-3;  ///< 16-bit two's complement
inline constexpr std::int32_t kAccelRatedLsb = 32000;  ///< ±40 g
inline constexpr double kTempCPerLsb = 0.1;       ///< 0 LSB = 0 °C
inline constexpr double kStandardGravity_mps2 = 9.80665;

inline constexpr double kInternalRateHz = 2000.0;  ///< output rate 2000 / (DEC_RATE + 1)
inline constexpr int kMaxDecRate = 1999;
inline constexpr std::uint32_t kSclkHz = 1'000'000;  ///< burst limit (registers: 2 MHz)
inline constexpr std::uint16_t kStallUs = 16;        ///< tSTALL between 16-bit words
inline constexpr std::uint32_t kSelfTestMs = 20;     ///< data sheet 14 ms; Linux waits 20

}  // namespace navbox::drivers::adis16470
