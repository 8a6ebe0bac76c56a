// What navbox-rt's filter takes from the board file: the camera extrinsics
// ([camera]), the IMU's noise (the data sheet of [imu] model) and the
// odometry line and limits ([trigger], [filter]).
#pragma once

#include "hal/board/board_config.hpp"
#include "drivers/imu_noise.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::app {

/// The data-sheet noise of the board's IMU (beside its driver:
/// drivers/adis164xx/adis16407_noise.cpp, drivers/adis16470/adis16470_noise.cpp).
[[nodiscard]] drivers::ImuNoise imu_datasheet_noise(board::ImuModel model);
/// The same as the filter models it.
[[nodiscard]] estimation::ImuNoiseDensities imu_noise(board::ImuModel model);

/// The LR-INS options of an RT board.
[[nodiscard]] estimation::LrInsOptions filter_options(const board::BoardConfig& b);

}  // namespace navbox::app
