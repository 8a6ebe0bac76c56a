// The ADIS16407 user register map as the simulated chip implements it
// (ADIS16407 datasheet Rev. C, Table 8; PROD_ID 0x4017 at 0x56 per ADI's
// EngineerZone note; burst command 0x4200 per datasheet Figure 12). Kept
// independent of the driver's own table (drivers/adis164xx) on purpose: a
// mistake in one is caught by the other in the tests.
#pragma once

#include <cstdint>

namespace navbox::sim::adis16407 {

// Output data registers (read only). Every one carries ND (bit 15) and EA
// (bit 14); the burst read returns them in this order.
inline constexpr std::uint8_t kFlashCnt = 0x00;
inline constexpr std::uint8_t kSupplyOut = 0x02;  ///< 12-bit unsigned, 2.418 mV/LSB
inline constexpr std::uint8_t kXGyroOut = 0x04;   ///< 14-bit two's complement
inline constexpr std::uint8_t kYGyroOut = 0x06;
inline constexpr std::uint8_t kZGyroOut = 0x08;
inline constexpr std::uint8_t kXAcclOut = 0x0A;  ///< 14-bit two's complement, 3.333 mg/LSB
inline constexpr std::uint8_t kYAcclOut = 0x0C;
inline constexpr std::uint8_t kZAcclOut = 0x0E;
inline constexpr std::uint8_t kXMagnOut = 0x10;  ///< 14-bit two's complement, 0.5 mgauss/LSB
inline constexpr std::uint8_t kYMagnOut = 0x12;
inline constexpr std::uint8_t kZMagnOut = 0x14;
inline constexpr std::uint8_t kBaroOut = 0x16;   ///< 14-bit unsigned, 0.08 mbar/LSB
inline constexpr std::uint8_t kBaroOutL = 0x18;  ///< 8-bit unsigned, 0.08/256 mbar/LSB
inline constexpr std::uint8_t kTempOut =
    0x1A;  ///< 12-bit two's complement, 0.136 degC/LSB, 0 = 25 degC
inline constexpr std::uint8_t kAuxAdc = 0x1C;    ///< 12-bit unsigned, 0.8059 mV/LSB
inline constexpr int kOutputRegisterCount = 14;  ///< SUPPLY_OUT .. AUX_ADC

// Calibration (read/write).
inline constexpr std::uint8_t kXGyroOff = 0x1E;  ///< 12-bit two's complement, 0.0125 deg/s/LSB
inline constexpr std::uint8_t kYGyroOff = 0x20;
inline constexpr std::uint8_t kZGyroOff = 0x22;
inline constexpr std::uint8_t kXAcclOff = 0x24;  ///< 12-bit two's complement, 3.333 mg/LSB
inline constexpr std::uint8_t kYAcclOff = 0x26;
inline constexpr std::uint8_t kZAcclOff = 0x28;
inline constexpr std::uint8_t kXMagnHif = 0x2A;
inline constexpr std::uint8_t kZMagnSif = 0x34;

// Control.
inline constexpr std::uint8_t kGpioCtrl = 0x36;
inline constexpr std::uint8_t kMscCtrl = 0x38;
inline constexpr std::uint8_t kSmplPrd = 0x3A;
inline constexpr std::uint8_t kSensAvg = 0x3C;
inline constexpr std::uint8_t kSlpCnt = 0x3E;
inline constexpr std::uint8_t kDiagStat = 0x40;
inline constexpr std::uint8_t kGlobCmd = 0x42;  ///< write: commands; read command 0x4200: burst
inline constexpr std::uint8_t kAlmMag1 = 0x44;
inline constexpr std::uint8_t kAuxDac = 0x4E;
inline constexpr std::uint8_t kLotId1 = 0x52;
inline constexpr std::uint8_t kLotId2 = 0x54;
inline constexpr std::uint8_t kProdId = 0x56;
inline constexpr std::uint8_t kSerialNum = 0x58;

inline constexpr std::uint16_t kProductId16407 = 0x4017;

// Output register flags.
inline constexpr std::uint16_t kNewData = 1u << 15;
inline constexpr std::uint16_t kErrorAlarm = 1u << 14;

// MSC_CTRL bits.
inline constexpr std::uint16_t kMscMemoryTest = 1u << 11;
inline constexpr std::uint16_t kMscInternalSelfTest = 1u << 10;
inline constexpr std::uint16_t kMscDataReadyEnable = 1u << 2;
inline constexpr std::uint16_t kMscDataReadyActiveHigh = 1u << 1;
inline constexpr std::uint16_t kMscDataReadyDio2 = 1u << 0;

// GLOB_CMD bits.
inline constexpr std::uint16_t kGlobSoftwareReset = 1u << 7;
inline constexpr std::uint16_t kGlobFlashUpdate = 1u << 3;
inline constexpr std::uint16_t kGlobFactoryCalibration = 1u << 1;

// DIAG_STAT bits.
inline constexpr int kDiagZAcclFail = 15;
inline constexpr int kDiagYAcclFail = 14;
inline constexpr int kDiagXAcclFail = 13;
inline constexpr int kDiagXGyroFail = 12;
inline constexpr int kDiagYGyroFail = 11;
inline constexpr int kDiagZGyroFail = 10;
inline constexpr int kDiagAlarm2 = 9;
inline constexpr int kDiagAlarm1 = 8;
inline constexpr int kDiagBaroFail = 7;
inline constexpr int kDiagFlashTest = 6;
inline constexpr int kDiagSelfTest = 5;
inline constexpr int kDiagOverrange = 4;
inline constexpr int kDiagSpiFail = 3;
inline constexpr int kDiagFlashUpdate = 2;
inline constexpr int kDiagSupplyHigh = 1;
inline constexpr int kDiagSupplyLow = 0;

// Defaults after power-on / software reset.
inline constexpr std::uint16_t kMscCtrlDefault = 0x0006;  ///< data ready on DIO1, active high
inline constexpr std::uint16_t kSmplPrdDefault = 0x0001;  ///< 819.2 SPS
inline constexpr std::uint16_t kSensAvgDefault = 0x0402;  ///< +-300 deg/s, 4-tap Bartlett

// Timing (datasheet Table 2 and the Linux adis16400 driver's timeouts).
inline constexpr std::uint32_t kStallFastUs = 9;       ///< SMPL_PRD <= 0x09
inline constexpr std::uint32_t kStallLowPowerUs = 75;  ///< SMPL_PRD >= 0x0A or time base 1
inline constexpr std::uint32_t kSclkMaxFastHz = 2'000'000;
inline constexpr std::uint32_t kSclkMaxLowPowerHz = 300'000;
inline constexpr std::uint32_t kSclkMaxBurstHz = 1'000'000;
inline constexpr std::int64_t kSelfTestNs = 12'000'000;

// Internal sample clock: SMPL_PRD time base 0 = 0.61035 ms, 1 = 18.921 ms.
inline constexpr double kTimeBase0_s = 0.61035e-3;
inline constexpr double kTimeBase1_s = 18.921e-3;

}  // namespace navbox::sim::adis16407
