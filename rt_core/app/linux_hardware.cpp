#include "rt_core/app/linux_hardware.hpp"

#include <cmath>
#include <cstdio>
#include <span>
#include <string>

#include "rt_core/app/static_alignment.hpp"

namespace navbox::app {

namespace lx = hal::linux_port;

StartStatus LinuxHardware::open(const board::BoardConfig& b, const estimation::LrInsOptions& /*filter*/,
                                const control::VehicleParameters& /*vehicle*/) {
  if (b.hal_port == board::HalPort::kMock) {
    std::fprintf(stderr, "navbox-rt: board '%s' has hal_port = mock: its devices are simulated; run it with "
                 "navbox-rt-sim, the simulation build of navbox-rt\n", b.name.c_str());
    return 2;
  }
  if (!b.can) {
    std::fprintf(stderr, "navbox-rt: board '%s' has no [can] section: the autopilot link needs one\n", b.name.c_str());
    return 2;
  }
  if (const hal::Status s = spidev_.open(b.imu->spi_device.c_str()); !s) {
    return start_failure(("IMU SPI device " + b.imu->spi_device).c_str(), s, "is spidev enabled in the device tree?");
  }
  devices_.imu_spi = &spidev_;
  if (b.imu->data_ready) {
    const std::string chip = "/dev/" + b.imu->data_ready->chip;
    const std::uint32_t offset = b.imu->data_ready->line;
    lx::GpioV2LineOptions g;
    g.chip_path = chip.c_str();
    g.offsets = std::span<const std::uint32_t>(&offset, 1);
    if (const hal::Status s = data_ready_line_.open(g); !s) {
      return start_failure(("IMU data-ready line on " + chip).c_str(), s);
    }
    devices_.imu_data_ready = &data_ready_line_;
  }
  const std::string chip = "/dev/" + b.trigger->gpio_chip;
  lx::GpioV2LineOptions g;
  g.chip_path = chip.c_str();
  g.offsets = std::span<const std::uint32_t>(b.trigger->gpio_lines.data(), b.trigger->gpio_lines.size());
  g.rising = b.trigger->edge != board::TriggerEdge::kFalling;
  g.falling = b.trigger->edge != board::TriggerEdge::kRising;
  g.debounce_us = b.trigger->debounce_us;
  if (const hal::Status s = trigger_lines_.open(g); !s) {
    return start_failure(("camera trigger lines on " + chip).c_str(), s);
  }
  devices_.trigger_gpio = &trigger_lines_;
  if (const hal::Status s = socket_can_.open(b.can->interface.c_str()); !s) {
    return start_failure(("autopilot CAN interface " + b.can->interface).c_str(), s,
                         "is it up? ip link set can0 up type can bitrate 1000000");
  }
  devices_.autopilot_bus = &socket_can_;
  return 0;
}

StartStatus LinuxHardware::initial_state(drivers::ImuDriver& imu, hal::Clock& clock, const board::BoardConfig& b,
                                         std::int64_t /*t0_ns*/, double datum_sigma_m, InitialState& out) {
  StaticAlignment alignment;
  if (const hal::Status s = align_at_rest(imu, clock, b.imu->sample_rate_hz, alignment); !s) {
    return start_failure("static alignment (keep the vehicle still at start-up)", s);
  }
  out.x0 = alignment.x0;
  out.t_ns = alignment.t_ns;
  out.sigma = alignment.sigmas;
  out.sigma.height_m = std::hypot(out.sigma.pos_m, datum_sigma_m);
  return 0;
}

}  // namespace navbox::app
