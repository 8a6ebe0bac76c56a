// Device rules of a board (see board_rules.hpp): IMU rate and SPI limits,
// trigger debounce, the filter's clone capacity, the camera extrinsics,
// device names for the HAL port, CAN bit rate, DDS names, and the toolchain
// file.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "hal/board/adis_limits.hpp"
#include "hal/board/board_rules.hpp"
#include "hal/board/device_names.hpp"
#include "hal/board/rule_context.hpp"

namespace navbox::board {
namespace {

using rules::num;
using rules::Use;

constexpr double kMaxLeverArm_m = 1.0;
constexpr double kUnitQuaternionTolerance = 1e-3;

class DeviceRules : public rules::RuleContext {
 public:
  using RuleContext::RuleContext;

  void imu() {
    if (!c_.imu || !ok("imu", "model")) return;
    const ImuConfig& imu = *c_.imu;
    const AdisLimits& limits = adis_limits(imu.model);
    const std::string model(limits.name);
    if (ok("imu", "spi_mode") && imu.spi_mode != limits.spi_mode) {
      add(where("imu", "spi_mode"), "spi_mode " + std::to_string(imu.spi_mode) +
                                       " is wrong for the " + model + ": it needs SPI mode " +
                                       std::to_string(limits.spi_mode) + " (CPOL = 1, CPHA = 1)");
    }
    std::optional<int> divider;
    if (ok("imu", "sample_rate_hz") && ok("imu", "sample_clock")) {
      const double rate = imu.sample_rate_hz;
      const SourcePosition at = where("imu", "sample_rate_hz");
      const double internal_max = limits.internal_base_hz / limits.min_divider;
      if (!(rate > 0.0)) {
        add(at, "sample_rate_hz " + num(rate) + " must be positive");
      } else if (imu.sample_clock == SampleClock::kInternal) {
        divider = internal_divider(limits, rate);
        if (rate > internal_max * (1.0 + 1e-9)) {
          add(at, "sample_rate_hz " + num(rate) + " exceeds the " + model +
                      "'s internal sample clock (" + num(internal_max) + " Hz at most" +
                      (limits.external_max_hz > 0.0 ? "; an external sample clock allows up to " +
                                                          num(limits.external_max_hz) + " Hz"
                                                    : std::string()) +
                      ")");
        } else if (!divider) {
          const int below = static_cast<int>(std::ceil(limits.internal_base_hz / rate));
          add(at, "sample_rate_hz " + num(rate) + " is not a rate the " + model +
                      "'s internal clock gives (" + num(limits.internal_base_hz) +
                      " Hz / divider): nearest are " + num(limits.internal_base_hz / below) +
                      " and " + num(limits.internal_base_hz / (below - 1)) + " Hz");
        }
      } else if (limits.external_max_hz <= 0.0) {
        add(where("imu", "sample_clock"), "sample_clock = external is not supported for the " +
                                             model + " by navbox: use internal");
      } else if (rate > limits.external_max_hz) {
        add(at, "sample_rate_hz " + num(rate) + " exceeds the " + model +
                    "'s external sample clock limit (" + num(limits.external_max_hz) + " Hz)");
      }
    }
    if (ok("imu", "spi_speed_hz")) {
      const bool low_power =
          divider && limits.low_power_spi_hz > 0 && *divider >= limits.low_power_min_divider;
      const std::uint32_t max = low_power ? limits.low_power_spi_hz : limits.max_spi_hz;
      if (imu.spi_speed_hz > max) {
        add(where("imu", "spi_speed_hz"),
            "spi_speed_hz " + std::to_string(imu.spi_speed_hz) + " exceeds the " + model +
                "'s SPI clock limit of " + std::to_string(max) + " Hz" +
                (low_power ? " at sample rates this low (low-power mode)" : ""));
      }
    }
  }

  void trigger() {
    if (!c_.trigger || !ok("trigger", "camera_rate_hz")) return;
    const TriggerConfig& t = *c_.trigger;
    if (!(t.camera_rate_hz > 0.0) || t.camera_rate_hz > 1000.0) {
      add(where("trigger", "camera_rate_hz"),
          "camera_rate_hz " + num(t.camera_rate_hz) + " must be in (0, 1000]");
      return;
    }
    const double half_period_us = 0.5e6 / t.camera_rate_hz;
    if (ok("trigger", "debounce_us") && t.debounce_us >= half_period_us) {
      add(where("trigger", "debounce_us"),
          "debounce_us " + std::to_string(t.debounce_us) +
              " is not below half the camera period (" + num(half_period_us) + " us at " +
              num(t.camera_rate_hz) + " Hz): triggers would be lost");
    }
  }

  void filter() {
    if (!c_.filter) return;
    const FilterConfig& f = *c_.filter;
    if (ok("filter", "baro_sigma_m") && f.baro_sigma_m != 0.0) {
      if (!(f.baro_sigma_m > 0.0)) {
        add(where("filter", "baro_sigma_m"), "baro_sigma_m must be positive (leave it out to not fuse the barometer)");
      } else if (c_.imu && ok("imu", "model") && c_.imu->model != ImuModel::kAdis16407) {
        add(where("filter", "baro_sigma_m"), "baro_sigma_m is set but the " + std::string(adis_limits(c_.imu->model).name) +
                                                " has no barometer (only the ADIS16407 has BARO_OUT)");
      }
    }
    if (ok("filter", "odometry_max_delay_s") && !(f.odometry_max_delay_s > 0.0)) {
      add(where("filter", "odometry_max_delay_s"), "odometry_max_delay_s must be positive");
      return;
    }
    if (!ok("filter", "odometry_max_delay_s") || !ok("filter", "max_clones") ||
        !ok("filter", "max_keyframes") || !c_.trigger || !ok("trigger", "camera_rate_hz") ||
        !(c_.trigger->camera_rate_hz > 0.0)) {
      return;
    }
    // Worst case of the thesis: the keyframes the VO holds plus the triggers in flight.
    const int in_flight =
        static_cast<int>(std::ceil(f.odometry_max_delay_s * c_.trigger->camera_rate_hz - 1e-9));
    const int lines = std::max<int>(1, static_cast<int>(c_.trigger->gpio_lines.size()));
    const int needed = f.max_keyframes + in_flight * lines;
    if (needed > f.max_clones) {
      add(where("filter", "max_clones"),
          "max_clones " + std::to_string(f.max_clones) + " is fewer than the worst case " +
              std::to_string(needed) + " = max_keyframes " + std::to_string(f.max_keyframes) +
              " + " + std::to_string(in_flight) +
              " triggers in flight (odometry_max_delay_s x camera_rate_hz) x " +
              std::to_string(lines) + " line(s)");
    }
  }

  /// The camera extrinsics: a lever arm a navigation box can have, a unit quaternion.
  void camera() {
    if (!c_.camera) return;
    const CameraConfig& cam = *c_.camera;
    if (ok("camera", "p_body_cam_m")) {
      const auto& p = cam.p_body_cam_m;
      const double length_m = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (length_m > kMaxLeverArm_m) {
        add(where("camera", "p_body_cam_m"),
            "p_body_cam_m puts the camera " + num(length_m) + " m from the IMU, more than " +
                num(kMaxLeverArm_m) + " m on one navigation box: the lever arm is in metres");
      }
    }
    if (ok("camera", "q_body_cam_wxyz")) {
      const auto& q = cam.q_body_cam_wxyz;
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
        add(where("camera", "q_body_cam_wxyz"),
            "q_body_cam_wxyz has norm " + num(norm) +
                ", not a unit quaternion (w, x, y, z): normalize it (within " +
                num(kUnitQuaternionTolerance) + ")");
      }
    }
  }

  void device_name(std::string_view section, std::string_view key, const std::string& value,
                   bool (*valid)(std::string_view), std::string_view linux_form) {
    if (!ok(section, key) || !ok("board", "hal_port")) return;
    const std::string setting =
        "'" + std::string(key) + " = \"" + value + "\"' in [" + std::string(section) + "]";
    if (c_.hal_port == HalPort::kMock && value != "mock") {
      add(where(section, key),
          setting + ": hal_port = \"mock\" runs on simulated devices, write \"mock\"");
    } else if (c_.hal_port == HalPort::kLinux && !valid(value)) {
      add(where(section, key),
          setting + ": expected " + std::string(linux_form) + " for hal_port = \"linux\"");
    }
  }

  void devices() {
    if (c_.imu) {
      device_name("imu", "spi_device", c_.imu->spi_device, is_spidev,
                  "/dev/spidev<bus>.<chip select>");
      if (c_.imu->data_ready) {
        device_name("imu", "data_ready_gpio_chip", c_.imu->data_ready->chip, is_gpiochip,
                    "gpiochip<N> or \"none\"");
      }
    }
    if (c_.trigger)
      device_name("trigger", "gpio_chip", c_.trigger->gpio_chip, is_gpiochip, "gpiochip<N>");
    if (c_.can) {
      device_name("can", "interface", c_.can->interface, is_interface_name,
                  "a network interface name (can0)");
      if (ok("can", "bitrate_bps")) {
        constexpr std::uint32_t kRates[] = {10'000,  20'000,  50'000,  100'000,  125'000,
                                            250'000, 500'000, 800'000, 1'000'000};
        if (std::find(std::begin(kRates), std::end(kRates), c_.can->bitrate_bps) ==
            std::end(kRates)) {
          add(where("can", "bitrate_bps"),
              "bitrate_bps " + std::to_string(c_.can->bitrate_bps) +
                  " is not a standard CAN bit rate (10000, 20000, 50000, 100000, "
                  "125000, 250000, 500000, 800000, 1000000)");
        }
      }
    }
    if (ok("dds", "interface") && !is_interface_name(c_.dds.interface)) {
      add(where("dds", "interface"), "'" + c_.dds.interface +
                                        "' in [dds] is not a network interface name "
                                        "(1..15 letters, digits, '_', '-', '.')");
    }
    for (const std::string& peer : c_.dds.peers) {
      if (!is_peer(peer)) {
        add(where("dds", "peers"),
            "peer '" + peer + "' in [dds] is neither an IPv4 address nor a host name");
      }
    }
  }

  void toolchain(const std::filesystem::path& root) {
    if (!ok("board", "toolchain") || c_.toolchain == "host") return;
    const SourcePosition at = where("board", "toolchain");
    const std::filesystem::path file = root / c_.toolchain;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      add(at, "toolchain file '" + c_.toolchain + "' does not exist (looked for " + file.string() +
                  "; paths are relative to the project root, or write 'host')");
      return;
    }
    if (!ok("board", "arch")) return;
    // The toolchain must build for the board's architecture: compare its CMAKE_SYSTEM_PROCESSOR.
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto key = text.find("set(CMAKE_SYSTEM_PROCESSOR");
    if (key == std::string::npos) {
      add(at, "toolchain file '" + c_.toolchain + "' does not set(CMAKE_SYSTEM_PROCESSOR ...)");
      return;
    }
    std::istringstream rest(
        text.substr(key + std::string_view("set(CMAKE_SYSTEM_PROCESSOR").size()));
    std::string processor;
    rest >> processor;
    processor.erase(std::remove(processor.begin(), processor.end(), ')'), processor.end());
    const std::string_view expected = c_.arch == Arch::kArmhf ? "arm" : to_string(c_.arch);
    if (processor != expected) {
      add(at, "toolchain file '" + c_.toolchain + "' builds for '" + processor +
                  "', but arch = " + std::string(to_string(c_.arch)) +
                  " needs CMAKE_SYSTEM_PROCESSOR " + std::string(expected));
    }
  }
};

}  // namespace

void check_device_rules(const BoardConfig& config, const ParsedKeys& parsed,
                        const std::filesystem::path& project_root, ErrorSink& errors) {
  DeviceRules r(config, parsed, errors);
  r.imu();
  r.trigger();
  r.filter();
  r.camera();
  r.devices();
  r.toolchain(project_root);
}

}  // namespace navbox::board
