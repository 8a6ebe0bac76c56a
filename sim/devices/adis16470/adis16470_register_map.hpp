// The ADIS16470 user register map as the simulated chip implements it
// (ADIS16470 data sheet Rev. C, Table 8 "User Register Memory Map"; burst
// read order and checksum, Figure 23 and "Burst Read Function"; the bit
// fields as Linux drivers/iio/imu/adis16475.c uses them). Kept independent of
// the driver's own table (drivers/adis16470) on purpose: a mistake in one is
// caught by the other in the tests.
#pragma once

#include <cstdint>

namespace navbox::sim::adis16470 {

// Output data (read only). Unlike the ADIS164xx, no output word carries flags:
// the burst carries DIAG_STAT itself, DATA_CNTR and a checksum.
inline constexpr std::uint8_t kDiagStat = 0x02;
inline constexpr std::uint8_t kXGyroLow = 0x04;   ///< lower 16 bits of the 32-bit rate
inline constexpr std::uint8_t kXGyroOut = 0x06;   ///< 16-bit two's complement, 0.1 °/s/LSB
inline constexpr std::uint8_t kYGyroLow = 0x08;
inline constexpr std::uint8_t kYGyroOut = 0x0A;
inline constexpr std::uint8_t kZGyroLow = 0x0C;
inline constexpr std::uint8_t kZGyroOut = 0x0E;
inline constexpr std::uint8_t kXAcclLow = 0x10;
inline constexpr std::uint8_t kXAcclOut = 0x12;   ///< 16-bit two's complement, 1.25 mg/LSB
inline constexpr std::uint8_t kYAcclLow = 0x14;
inline constexpr std::uint8_t kYAcclOut = 0x16;
inline constexpr std::uint8_t kZAcclLow = 0x18;
inline constexpr std::uint8_t kZAcclOut = 0x1A;
inline constexpr std::uint8_t kTempOut = 0x1C;    ///< 16-bit two's complement, 0.1 °C/LSB
inline constexpr std::uint8_t kTimeStamp = 0x1E;  ///< sync modes only (not modelled: 0)
inline constexpr std::uint8_t kDataCntr = 0x22;   ///< +1 per output sample, wraps at 0xFFFF
inline constexpr std::uint8_t kXDeltangLow = 0x24;  ///< 0x24..0x3A delta angle / velocity
inline constexpr std::uint8_t kZDeltvelOut = 0x3A;

// Calibration (read/write): 32-bit bias, HIGH word in output LSB, LOW word
// in output LSB / 65536, added to every sample.
inline constexpr std::uint8_t kXgBiasLow = 0x40;
inline constexpr std::uint8_t kXgBiasHigh = 0x42;
inline constexpr std::uint8_t kXaBiasLow = 0x4C;
inline constexpr std::uint8_t kZaBiasHigh = 0x56;

// Control.
inline constexpr std::uint8_t kFiltCtrl = 0x5C;  ///< [2:0] Bartlett FIR, 2^N taps per stage, N 0..6
inline constexpr std::uint8_t kRangMdl = 0x5E;   ///< read only: gyro range model
inline constexpr std::uint8_t kMscCtrl = 0x60;
inline constexpr std::uint8_t kUpScale = 0x62;
inline constexpr std::uint8_t kDecRate = 0x64;   ///< output rate 2000 / (DEC_RATE + 1), 0..1999
inline constexpr std::uint8_t kNullCnfg = 0x66;
inline constexpr std::uint8_t kGlobCmd = 0x68;   ///< write: commands; read command 0x6800: burst
inline constexpr std::uint8_t kFirmRev = 0x6C;
inline constexpr std::uint8_t kFirmDm = 0x6E;
inline constexpr std::uint8_t kFirmY = 0x70;
inline constexpr std::uint8_t kProdId = 0x72;
inline constexpr std::uint8_t kSerialNum = 0x74;
inline constexpr std::uint8_t kUserScr1 = 0x76;
inline constexpr std::uint8_t kUserScr3 = 0x7A;
inline constexpr std::uint8_t kFlshCntLow = 0x7C;
inline constexpr std::uint8_t kFlshCntHigh = 0x7E;

inline constexpr std::uint16_t kProductId16470 = 0x4056;  ///< 16470 decimal

// Burst: DIAG_STAT, X/Y/Z_GYRO_OUT, X/Y/Z_ACCL_OUT, TEMP_OUT, DATA_CNTR, checksum
// (the 16-bit sum of the 18 bytes before it).
inline constexpr int kBurstWords = 10;

// MSC_CTRL bits.
inline constexpr std::uint16_t kMscDataReadyActiveHigh = 1u << 0;
inline constexpr std::uint16_t kMscSyncPolarityRising = 1u << 1;
inline constexpr std::uint16_t kMscSyncModeMask = 0x7u << 2;  ///< 000: internal clock
inline constexpr std::uint16_t kMscLinearGCompensation = 1u << 6;
inline constexpr std::uint16_t kMscPercussionAlignment = 1u << 7;
inline constexpr std::uint16_t kMscWritableMask = 0x00DF;  ///< bits 0-4, 6, 7

// GLOB_CMD bits.
inline constexpr std::uint16_t kGlobFactoryRestore = 1u << 1;
inline constexpr std::uint16_t kGlobSelfTest = 1u << 2;
inline constexpr std::uint16_t kGlobFlashUpdate = 1u << 3;
inline constexpr std::uint16_t kGlobFlashTest = 1u << 4;
inline constexpr std::uint16_t kGlobSoftwareReset = 1u << 7;

// DIAG_STAT bits (0 and 8-15 reserved, read 0).
inline constexpr int kDiagDataPathOverrun = 1;
inline constexpr int kDiagFlashUpdateFail = 2;
inline constexpr int kDiagSpiError = 3;
inline constexpr int kDiagStandby = 4;
inline constexpr int kDiagSensorFailure = 5;
inline constexpr int kDiagMemoryFailure = 6;
inline constexpr int kDiagClockError = 7;

// Defaults after power-on / software reset.
inline constexpr std::uint16_t kMscCtrlDefault = 0x00C1;
inline constexpr std::uint16_t kDecRateDefault = 0x0000;  ///< 2000 SPS
inline constexpr std::uint16_t kFiltCtrlDefault = 0x0000;
inline constexpr std::uint16_t kUpScaleDefault = 0x07D0;
inline constexpr std::uint16_t kNullCnfgDefault = 0x070A;

// Scales and ranges (data sheet Table 1; Linux adis16475.c: gyro 10 LSB per
// °/s, accelerometer 800 LSB per g, temperature 0.1 °C with no offset).
inline constexpr double kGyroDpsPerLsb = 0.1;
inline constexpr double kGyroRatedDps = 2000.0;
inline constexpr double kAccelGPerLsb = 1.25e-3;
inline constexpr double kAccelRatedG = 40.0;
inline constexpr double kTempCPerLsb = 0.1;

// Timing (data sheet Table 2 and Table 10; Linux adis1647x timeouts).
inline constexpr double kInternalRateHz = 2000.0;
inline constexpr std::uint32_t kStallUs = 16;  ///< between 16-bit words outside a burst
inline constexpr std::uint32_t kSclkMaxHz = 2'000'000;
inline constexpr std::uint32_t kSclkMaxBurstHz = 1'000'000;
inline constexpr std::int64_t kSelfTestNs = 14'000'000;
inline constexpr std::int64_t kSoftwareResetNs = 193'000'000;

}  // namespace navbox::sim::adis16470
