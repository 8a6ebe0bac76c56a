// Helpers for the board-file tests: a temporary project (boards/<name>/ and
// toolchains/ under a fresh temp folder), a valid base board in TOML, and
// edits of one key that return the line they touched, so tests can check line
// numbers. Values are written as TOML: strings in quotes (quoted("rt")).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hal/board/board.hpp"

namespace navbox::board::test {

namespace fs = std::filesystem;

/// A valid role = rt board on the mock port (what every error test starts from).
inline constexpr std::string_view kBaseBoard = R"(# test board
[board]
name = "t"
description = "test board"
role = "rt"
arch = "x86_64"
toolchain = "host"
cpu_count = 2
hal_port = "mock"
vehicle = "../vehicles/test.toml"

[imu]
driver = "adis164xx"
model = "adis16407"
spi_device = "mock"
spi_mode = 3
spi_speed_hz = 2000000
sample_clock = "external"
sample_rate_hz = 1000
data_ready_gpio_chip = "none"
thread = "imu"

[trigger]
gpio_chip = "mock"
gpio_lines = [0]
edge = "rising"
camera_rate_hz = 14.6
debounce_us = 0
thread = "trigger"

[can]
interface = "mock"
bitrate_bps = 1000000
driver = "autopilot_can"
thread = "control"

[dds]
domain_id = 0
interface = "lo"
peers = ["127.0.0.1"]
thread = "link"

[filter]
scalar = "double"
max_clones = 12
max_keyframes = 5
odometry_max_delay_s = 0.3
max_updates_per_cycle = 4
thread = "filter"

[camera]
p_body_cam_m = [0.1, 0, 0]
q_body_cam_wxyz = [0.5, -0.5, 0.5, -0.5]

[thread.imu]
priority = 80
cpu = 1
stack_bytes = 262144
period_s = 0.001

[thread.trigger]
priority = 75
cpu = 1
stack_bytes = 131072

[thread.filter]
priority = 60
cpu = 0
stack_bytes = 262144
period_s = 0.01

[thread.control]
priority = 55
cpu = 0
stack_bytes = 131072
period_s = 0.01

[thread.link]
priority = 0
cpu = "any"
stack_bytes = 262144
)";

/// A TOML string: "rt" for rt.
inline std::string quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

/// Board text with line-addressed edits.
class BoardText {
 public:
  explicit BoardText(std::string_view text = kBaseBoard) {
    std::size_t pos = 0;
    while (pos < text.size()) {
      const auto end = text.find('\n', pos);
      lines_.emplace_back(text.substr(pos, end - pos));
      if (end == std::string_view::npos) break;
      pos = end + 1;
    }
  }
  /// 1-based line of the section header.
  int section(std::string_view name) const {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i] == "[" + std::string(name) + "]") return static_cast<int>(i + 1);
    }
    ADD_FAILURE() << "no section " << name;
    return 0;
  }
  /// 1-based line of key in section.
  int key(std::string_view sec, std::string_view k) const {
    for (std::size_t i = static_cast<std::size_t>(section(sec));
         i < lines_.size() && !lines_[i].starts_with("["); ++i) {
      if (lines_[i].starts_with(std::string(k) + " =")) return static_cast<int>(i + 1);
    }
    ADD_FAILURE() << "no key " << k << " in " << sec;
    return 0;
  }
  int set(std::string_view sec, std::string_view k, std::string_view value) {
    const int l = key(sec, k);
    if (l > 0)
      lines_[static_cast<std::size_t>(l - 1)] = std::string(k) + " = " + std::string(value);
    return l;
  }
  /// Removes the key; returns the section header's line.
  int remove(std::string_view sec, std::string_view k) {
    const int l = key(sec, k);
    if (l > 0) lines_.erase(lines_.begin() + (l - 1));
    return section(sec);
  }
  /// Inserts a line right after the section header; returns its line.
  int add(std::string_view sec, std::string_view line) {
    const int h = section(sec);
    lines_.insert(lines_.begin() + h, std::string(line));
    return h + 1;
  }
  /// Removes a whole section (header to the next header).
  void remove_section(std::string_view sec) {
    auto first = lines_.begin() + (section(sec) - 1);
    auto last = first + 1;
    while (last != lines_.end() && !last->starts_with("[")) ++last;
    lines_.erase(first, last);
  }
  void append(std::string_view line) { lines_.emplace_back(line); }
  [[nodiscard]] int line_count() const { return static_cast<int>(lines_.size()); }
  [[nodiscard]] std::string str() const {
    std::string s;
    for (const auto& l : lines_) s += l + "\n";
    return s;
  }

 private:
  std::vector<std::string> lines_;
};

/// A temporary project root with boards/, toolchains/ and the vehicle file the
/// base board names (boards/vehicles/test.toml: the board reader only checks
/// that it exists; its contents are the vehicle reader's, tests/unit/vehicle_file);
/// removed at the end.
class TempProject {
 public:
  TempProject() {
    static int counter = 0;
    root_ = fs::temp_directory_path() /
            ("navbox-board-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "boards");
    fs::create_directories(root_ / "toolchains");
    fs::create_directories(root_ / "boards" / "vehicles");
    std::ofstream(root_ / "boards" / "vehicles" / "test.toml") << "# a vehicle file\n";
  }
  ~TempProject() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  TempProject(const TempProject&) = delete;
  TempProject& operator=(const TempProject&) = delete;

  fs::path write_board(const std::string& name, const std::string& text) const {
    const fs::path dir = root_ / "boards" / name;
    fs::create_directories(dir);
    std::ofstream(dir / "board.toml", std::ios::binary) << text;
    return dir;
  }
  /// A folder with only a file of another name (board.conf).
  fs::path write_board_as(const std::string& name, const std::string& file_name,
                          const std::string& text) const {
    const fs::path dir = root_ / "boards" / name;
    fs::create_directories(dir);
    std::ofstream(dir / file_name, std::ios::binary) << text;
    return dir;
  }
  void write_file(const std::string& relative, const std::string& text) const {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative, std::ios::binary) << text;
  }
  [[nodiscard]] const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

inline std::vector<BoardError> errors_of(
    const std::variant<BoardConfig, std::vector<BoardError>>& result) {
  if (const auto* e = std::get_if<std::vector<BoardError>>(&result)) return *e;
  return {};
}

inline std::string dump(const std::vector<BoardError>& errors) {
  std::string s;
  for (const auto& e : errors) s += format(e) + "\n";
  return s;
}

/// True if some error is at line and column and contains text.
inline bool has_error_at(const std::vector<BoardError>& errors, int line, int column,
                         std::string_view text) {
  for (const auto& e : errors) {
    if (e.line == line && e.column == column && e.message.find(text) != std::string::npos)
      return true;
  }
  return false;
}

/// True if some error is at line and contains text.
inline bool has_error(const std::vector<BoardError>& errors, int line, std::string_view text) {
  for (const auto& e : errors) {
    if (e.line == line && e.message.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace navbox::board::test
