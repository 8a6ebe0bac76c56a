// What navbox-rt's filter takes from the board file: the camera extrinsics
// ([camera]), the IMU's noise (the data sheet of [imu] model) and the
// odometry line and limits ([trigger], [filter]).
#pragma once

#include <optional>

#include "hal/board/board_config.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::app {

/// The data-sheet noise of the board's IMU as the filter models it; empty for
/// a part navbox has no driver for (drivers/adis164xx drives the
/// ADIS16400/16405/16407; the ADIS1647x register map is another driver).
[[nodiscard]] std::optional<estimation::ImuNoiseDensities> imu_noise(board::ImuModel model);

/// The LR-INS options of an RT board whose IMU imu_noise() knows.
[[nodiscard]] estimation::LrInsOptions filter_options(const board::BoardConfig& b);

}  // namespace navbox::app
