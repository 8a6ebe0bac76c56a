// A real board's hardware under navbox-rt: the IMU on spidev, its data-ready
// line and the camera trigger lines on the GPIO character device (uAPI v2),
// the autopilot on SocketCAN, as the board file names them. The filter starts
// from a static alignment: the vehicle stands still while the IMU is averaged.
#pragma once

#include "hal/linux/gpio_v2_edge_input.hpp"
#include "hal/linux/socket_can.hpp"
#include "hal/linux/spidev_device.hpp"
#include "rt_core/app/rt_hardware.hpp"

namespace navbox::app {

class LinuxHardware final : public RtHardware {
 public:
  [[nodiscard]] StartStatus open(const board::BoardConfig& b, const estimation::LrInsOptions& filter,
                                 const control::VehicleParameters& vehicle) override;
  [[nodiscard]] RtDevices devices() override { return devices_; }
  [[nodiscard]] StartStatus initial_state(drivers::ImuDriver& imu, hal::Clock& clock, const board::BoardConfig& b,
                                          std::int64_t t0_ns, double datum_sigma_m, InitialState& out) override;

 private:
  hal::linux_port::SpidevDevice spidev_;
  hal::linux_port::GpioV2EdgeInput data_ready_line_;
  hal::linux_port::GpioV2EdgeInput trigger_lines_;
  hal::linux_port::SocketCan socket_can_;
  RtDevices devices_;
};

}  // namespace navbox::app
