// A board as the rest of navbox sees it: what is wired where and how the
// threads run, typed and with units, read from boards/<name>/board.toml by
// load_board() (board_reader.hpp). Sections that only an RT board has (imu,
// trigger, can, filter, camera) are empty optionals on a companion board.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/board/source_position.hpp"

namespace navbox::board {

enum class Role : std::uint8_t { kRt, kCompanion };
enum class Arch : std::uint8_t { kX86_64, kArmhf, kAarch64 };
enum class HalPort : std::uint8_t { kLinux, kMock };
enum class ImuModel : std::uint8_t { kAdis16407, kAdis16470 };
enum class SampleClock : std::uint8_t { kInternal, kExternal };
enum class TriggerEdge : std::uint8_t { kRising, kFalling, kBoth };
enum class FilterScalar : std::uint8_t { kDouble, kFloat };

struct ThreadConfig {
  std::string name;             ///< "imu" for [thread.imu]
  int priority = 0;             ///< SCHED_FIFO 1..99; 0: not real-time (SCHED_OTHER)
  int cpu = -1;                 ///< CPU to pin to; -1: any ('cpu = "any"', non-RT threads only)
  std::size_t stack_bytes = 0;  ///< fixed stack, prefaulted
  double period_s = 0.0;        ///< wake-up period; 0: event-driven (no period_s key)
};

struct GpioLineRef {
  std::string chip;  ///< "gpiochip4" (/dev/gpiochip4), or "mock"
  unsigned line = 0;
};

struct ImuConfig {
  std::string driver;  ///< "adis164xx"
  ImuModel model = ImuModel::kAdis16407;
  std::string spi_device;  ///< "/dev/spidev1.0", or "mock"
  int spi_mode = 3;        ///< CPOL/CPHA
  std::uint32_t spi_speed_hz = 0;
  SampleClock sample_clock = SampleClock::kInternal;
  double sample_rate_hz = 0.0;
  std::optional<GpioLineRef> data_ready;  ///< none: the imu thread sleeps for its period
  std::string thread;                     ///< the thread that reads it
};

struct TriggerConfig {
  std::string gpio_chip;  ///< "gpiochip4", or "mock"
  std::vector<unsigned> gpio_lines;
  TriggerEdge edge = TriggerEdge::kRising;
  double camera_rate_hz = 0.0;    ///< trigger rate of the cameras
  std::uint32_t debounce_us = 0;  ///< kernel debounce of the lines (GPIO uAPI v2), 0: off
  std::string thread;
};

struct CanConfig {
  std::string interface;  ///< SocketCAN interface ("can0"), or "mock"
  std::uint32_t bitrate_bps = 0;
  std::string driver;  ///< "autopilot_can"
  std::string thread;  ///< the thread that commands the autopilot (control)
};

struct DdsConfig {
  int domain_id = 0;
  std::string interface;           ///< network interface Cyclone DDS binds to ("eth0", "lo")
  std::vector<std::string> peers;  ///< unicast peers; empty: multicast discovery
  std::string thread;              ///< the only thread that touches DDS (link)
};

struct FilterConfig {
  FilterScalar scalar = FilterScalar::kDouble;
  int max_clones = 0;                 ///< clone slots the filter is sized for
  int max_keyframes = 0;              ///< keyframes the VO may hold
  double odometry_max_delay_s = 0.0;  ///< older clones not named by a keyframe are released
  int max_updates_per_cycle = 0;      ///< measurements processed per filter cycle
  double baro_sigma_m = 0.0;          ///< the IMU's barometer as a height, 1 sigma; 0: not fused
  std::string thread;
};

/// Where the (left) camera sits on the navigation box: the extrinsics the
/// filter's delta-pose and PRF models use (Paper 3 eqs. 44-49) and, on a
/// mock board, where the simulated camera is mounted.
struct CameraConfig {
  std::array<double, 3> p_body_cam_m{};                ///< optical centre in the body (IMU) frame
  std::array<double, 4> q_body_cam_wxyz{1.0, 0, 0, 0};  ///< rotates camera vectors into the body frame, unit
};

struct DaemonConfig {
  std::string name;  ///< "stereo", "vo", "mapper", "mission"
  int cpu = -1;      ///< -1: any
  int nice = 0;
};

/// Where each key was found, so that later checks (check_against_host) can
/// name the line (and column) to fix.
class SourceMap {
 public:
  void set(std::string_view section, std::string_view key, SourcePosition at);
  void set(std::string_view section, std::string_view key, int line) { set(section, key, {line, 0}); }
  /// Position of section.key; of the table header if the key is absent; line 0 if neither.
  [[nodiscard]] SourcePosition position(std::string_view section, std::string_view key = {}) const;
  /// Line of section.key; of the table header if the key is absent; 0 if neither.
  [[nodiscard]] int line(std::string_view section, std::string_view key = {}) const {
    return position(section, key).line;
  }

 private:
  std::map<std::string, SourcePosition, std::less<>> positions_;
};

struct BoardConfig {
  std::filesystem::path file;  ///< the board.toml it was read from
  std::string name;
  std::string description;
  Role role = Role::kRt;
  Arch arch = Arch::kX86_64;
  std::string toolchain;                 ///< "host", or a path relative to the project root
  std::filesystem::path toolchain_file;  ///< resolved; empty for "host"
  int cpu_count = 0;
  std::vector<int> isolated_cpus;  ///< CPUs the kernel keeps free for the RT threads (isolcpus=)
  HalPort hal_port = HalPort::kMock;
  /// The vehicle file the board flies, as written ('vehicle' of [board], relative to the
  /// board folder); empty on a companion board.
  std::string vehicle;
  /// The vehicle file resolved against the board folder; checked to exist, read by
  /// control::load_vehicle() (rt_core/control/vehicle_file.hpp).
  std::filesystem::path vehicle_file;

  std::optional<ImuConfig> imu;
  std::optional<TriggerConfig> trigger;
  std::optional<CanConfig> can;
  DdsConfig dds;
  std::optional<FilterConfig> filter;
  std::optional<CameraConfig> camera;

  std::vector<ThreadConfig> threads;
  std::vector<DaemonConfig> daemons;
  SourceMap source;

  /// The thread of that name; throws std::out_of_range naming the board and
  /// the thread if there is none (a start-up programming error). Use
  /// find_thread() where absence is expected.
  [[nodiscard]] const ThreadConfig& thread(std::string_view thread_name) const;
  [[nodiscard]] const ThreadConfig* find_thread(std::string_view thread_name) const;
  /// The filter rate, 1 / period of the filter's thread; 0 without a filter.
  [[nodiscard]] double filter_hz() const;
};

[[nodiscard]] std::string_view to_string(Role v);
[[nodiscard]] std::string_view to_string(Arch v);
[[nodiscard]] std::string_view to_string(HalPort v);
[[nodiscard]] std::string_view to_string(ImuModel v);
[[nodiscard]] std::string_view to_string(SampleClock v);
[[nodiscard]] std::string_view to_string(TriggerEdge v);
[[nodiscard]] std::string_view to_string(FilterScalar v);

}  // namespace navbox::board
