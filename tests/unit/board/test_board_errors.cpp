// One test per validation rule of the board reader: each writes a bad board
// file to a temp project and checks the message and the line it names.
#include <gtest/gtest.h>

#include <random>

#include "board_test_util.hpp"
#include "hal/board/conf_file.hpp"

namespace navbox::board::test {
namespace {

class BoardErrors : public ::testing::Test {
 protected:
  std::vector<BoardError> load(const BoardText& text, const std::string& name = "t") {
    return errors_of(load_board(project_.write_board(name, text.str())));
  }
  std::vector<BoardError> load_raw(const std::string& text) {
    return errors_of(load_board(project_.write_board("t", text)));
  }
  TempProject project_;
  BoardText t_;
};

#define EXPECT_ERROR(errors, line, text)                               \
  EXPECT_TRUE(has_error(errors, line, text))                           \
      << "expected at line " << (line) << ": " << (text) << "\ngot:\n" \
      << dump(errors)

TEST_F(BoardErrors, UnknownSectionWithDidYouMean) {
  const int line = t_.add("thread.link", "[imuu]");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "unknown section [imuu] (did you mean 'imu'?)");
}

TEST_F(BoardErrors, ThreadSectionNeedsAName) {
  t_.append("[thread]");
  const int line = t_.line_count();
  EXPECT_ERROR(load(t_), line, "unknown section [thread]");
}

TEST_F(BoardErrors, UnknownKeyWithDidYouMeanFormatsAsFileLineMessage) {
  const int line = t_.add("thread.imu", "prio = 80");
  t_.remove("thread.imu", "priority");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "unknown key 'prio' in [thread.imu] (did you mean 'priority'?)");
  EXPECT_ERROR(e, t_.section("thread.imu"), "missing key 'priority' in [thread.imu]");
  bool formatted = false;
  for (const auto& error : e) {
    const std::string f = format(error);
    formatted |= f.ends_with("/boards/t/board.conf:" + std::to_string(line) +
                             ": unknown key 'prio' in [thread.imu] (did you mean 'priority'?)");
  }
  EXPECT_TRUE(formatted) << dump(e);
  EXPECT_EQ(e.size(), 2u) << "no cascade of follow-up errors:\n" << dump(e);
}

TEST_F(BoardErrors, DuplicateKey) {
  const int first = t_.key("thread.imu", "cpu");
  t_.append("cpu = 0");  // the file ends inside [thread.link]
  const int line = t_.line_count();
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "duplicate key 'cpu' in [thread.link] (first at line " +
                   std::to_string(t_.key("thread.link", "cpu")) + ")");
  (void)first;
}

TEST_F(BoardErrors, DuplicateSection) {
  t_.append("[imu]");
  const int line = t_.line_count();
  t_.append("spi_mode = 3");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "duplicate section [imu] (first at line " + std::to_string(t_.section("imu")) + ")");
}

TEST_F(BoardErrors, MissingRequiredKey) {
  const int header = t_.remove("imu", "spi_device");
  const auto e = load(t_);
  EXPECT_ERROR(e, header, "missing key 'spi_device' in [imu]");
  EXPECT_EQ(e.size(), 1u) << dump(e);
}

TEST_F(BoardErrors, MissingRequiredSection) {
  t_.remove_section("can");
  const auto e = load(t_);
  EXPECT_ERROR(e, 0, "missing section [can]: a role = rt board needs it");
}

TEST_F(BoardErrors, IntegerWithUnitInValue) {
  const int line = t_.set("imu", "spi_speed_hz", "2MHz");
  const auto e = load(t_);
  EXPECT_ERROR(
      e, line,
      "'spi_speed_hz = 2MHz' in [imu]: expected an integer in Hz; units belong in the key name");
  EXPECT_EQ(e.size(), 1u) << dump(e);
}

TEST_F(BoardErrors, NumberOfTheWrongType) {
  const int line = t_.set("thread.filter", "period_s", "10ms");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "expected a decimal number in seconds; units belong in the key name");
  const int nan_line = t_.set("thread.control", "period_s", "nan");
  EXPECT_ERROR(load(t_), nan_line, "expected a decimal number in seconds");
}

TEST_F(BoardErrors, UnknownWordWithDidYouMean) {
  const int line = t_.set("trigger", "edge", "raising");
  const auto e = load(t_);
  EXPECT_ERROR(
      e, line,
      "unknown value 'raising' for 'edge' in [trigger]: expected rising, falling or both (did you "
      "mean 'rising'?)");
}

TEST_F(BoardErrors, PriorityOutOfRange) {
  const int line = t_.set("thread.imu", "priority", "120");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "priority 120 of [thread.imu] is out of range 1..99 (SCHED_FIFO)");
  const int low = t_.set("thread.control", "priority", "0");
  EXPECT_ERROR(load(t_), low, "priority 0 of [thread.control] is out of range 1..99");
}

TEST_F(BoardErrors, PriorityOrderImuTriggerFilterControl) {
  const int line = t_.set("thread.trigger", "priority", "85");
  auto e = load(t_);
  EXPECT_ERROR(
      e, line,
      "priority 85 of [thread.trigger] must be below the 80 of [thread.imu]: the order is imu > "
      "trigger > filter > control");
  t_.set("thread.trigger", "priority", "75");
  const int control = t_.set("thread.control", "priority", "60");  // equal to the filter's
  e = load(t_);
  EXPECT_ERROR(e, control,
               "priority 60 of [thread.control] must be below the 60 of [thread.filter]");
}

TEST_F(BoardErrors, LinkThreadIsNotRealTime) {
  const int line = t_.set("thread.link", "priority", "20");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "the thread that talks DDS is not real-time, its priority must be 0 (SCHED_OTHER)");
}

TEST_F(BoardErrors, CpuBeyondTheBoardsCpuCount) {
  const int line = t_.set("thread.imu", "cpu", "2");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "cpu 2 in [thread.imu] does not exist on this board (cpu_count = 2: CPUs 0..1)");
  const int iso = t_.add("board", "isolated_cpus = 1, 5");
  EXPECT_ERROR(load(t_), iso, "isolated cpu 5 does not exist on this board");
}

TEST_F(BoardErrors, RealTimeThreadMustBePinned) {
  const int line = t_.set("thread.filter", "cpu", "any");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "'cpu = any' in [thread.filter]: a real-time thread must be pinned to one CPU");
}

TEST_F(BoardErrors, StackBelowTheMinimum) {
  const int line = t_.set("thread.trigger", "stack_bytes", "8192");
  auto e = load(t_);
  EXPECT_ERROR(e, line,
               "stack_bytes 8192 of [thread.trigger] is below the minimum 65536 for x86_64");
  t_.set("thread.trigger", "stack_bytes", "100000");
  EXPECT_ERROR(load(t_), line, "is not a multiple of the 4096-byte page");
}

TEST_F(BoardErrors, StackMinimumDependsOnTheArchitecture) {
  project_.write_file("toolchains/a64.cmake", "set(CMAKE_SYSTEM_PROCESSOR aarch64)\n");
  t_.set("board", "arch", "aarch64");
  t_.set("board", "toolchain", "toolchains/a64.cmake");
  const int line = t_.set("thread.trigger", "stack_bytes", "65536");
  EXPECT_ERROR(load(t_), line,
               "stack_bytes 65536 of [thread.trigger] is below the minimum 131072 for aarch64");
}

TEST_F(BoardErrors, PeriodNotPositive) {
  const int line = t_.set("thread.control", "period_s", "0");
  auto e = load(t_);
  EXPECT_ERROR(e, line, "period_s 0 of [thread.control] must be positive");
  t_.set("thread.control", "period_s", "-0.01");
  EXPECT_ERROR(load(t_), line, "period_s -0.01 of [thread.control] must be positive");
}

TEST_F(BoardErrors, PeriodicThreadWithoutPeriod) {
  const int header = t_.remove("thread.filter", "period_s");
  const auto e = load(t_);
  EXPECT_ERROR(
      e, header,
      "missing key 'period_s' in [thread.filter]: the thread runs the filter periodically");
}

TEST_F(BoardErrors, TriggerThreadIsEventDriven) {
  const int line = t_.add("thread.trigger", "period_s = 0.01");
  EXPECT_ERROR(load(t_), line, "is driven by GPIO edges: remove period_s");
}

TEST_F(BoardErrors, ImuThreadPeriodMustMatchTheSampleRate) {
  const int line = t_.set("thread.imu", "period_s", "0.002");
  EXPECT_ERROR(load(t_), line, "does not match the IMU's sample_rate_hz 1000 (expected 0.001 s");
}

TEST_F(BoardErrors, ImuRateAboveTheAdisMaximum) {
  t_.set("imu", "sample_clock", "internal");
  const int line = t_.key("imu", "sample_rate_hz");
  EXPECT_ERROR(
      load(t_), line,
      "sample_rate_hz 1000 exceeds the ADIS16407's internal sample clock (819.2 Hz at most; "
      "an external sample clock allows up to 1100 Hz)");
  t_.set("imu", "sample_clock", "external");
  t_.set("imu", "sample_rate_hz", "1200");
  t_.set("thread.imu", "period_s", "0.000833333333333333");
  EXPECT_ERROR(load(t_), line,
               "sample_rate_hz 1200 exceeds the ADIS16407's external sample clock limit (1100 Hz)");
}

TEST_F(BoardErrors, ImuRateTheInternalClockCannotGive) {
  t_.set("imu", "sample_clock", "internal");
  const int line = t_.set("imu", "sample_rate_hz", "700");
  EXPECT_ERROR(load(t_), line,
               "sample_rate_hz 700 is not a rate the ADIS16407's internal clock gives");
}

TEST_F(BoardErrors, ImuExternalClockUnsupportedOnTheAdis16470) {
  t_.set("imu", "model", "adis16470");
  const int line = t_.key("imu", "sample_clock");
  EXPECT_ERROR(load(t_), line,
               "sample_clock = external is not supported for the ADIS16470 by navbox");
}

TEST_F(BoardErrors, ImuSpiClockAndMode) {
  const int speed = t_.set("imu", "spi_speed_hz", "4000000");
  const int mode = t_.set("imu", "spi_mode", "0");
  auto e = load(t_);
  EXPECT_ERROR(e, speed,
               "spi_speed_hz 4000000 exceeds the ADIS16407's SPI clock limit of 2000000 Hz");
  EXPECT_ERROR(e, mode, "spi_mode 0 is wrong for the ADIS16407: it needs SPI mode 3");
  // 102.4 Hz is SMPL_PRD N_S = 15: low-power mode, SCLK <= 300 kHz.
  t_.set("imu", "spi_mode", "3");
  t_.set("imu", "spi_speed_hz", "1000000");
  t_.set("imu", "sample_clock", "internal");
  t_.set("imu", "sample_rate_hz", "102.4");
  t_.set("thread.imu", "period_s", "0.009765625");
  t_.set("thread.filter", "period_s", "0.01");
  e = load(t_);
  EXPECT_ERROR(e, speed, "limit of 300000 Hz at sample rates this low (low-power mode)");
}

TEST_F(BoardErrors, ThreadReferencedButNotDefined) {
  const int line = t_.set("filter", "thread", "filtr");
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "thread 'filtr' named in [filter] is not defined: add a [thread.filtr] section");
  EXPECT_ERROR(e, t_.section("thread.filter"),
               "[thread.filter] is not used by any section (did you mean 'filtr'?)");
}

TEST_F(BoardErrors, ThreadNameLongerThanLinuxKeeps) {
  t_.set("filter", "thread", "filter_estimator");
  t_.append("[thread.filter_estimator]");
  const int line = t_.line_count();
  t_.append("priority = 60");
  t_.append("cpu = 0");
  t_.append("stack_bytes = 262144");
  t_.append("period_s = 0.01");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "thread name 'filter_estimator' is longer than the 15 characters");
  EXPECT_ERROR(e, t_.section("thread.filter"), "[thread.filter] is not used by any section");
}

TEST_F(BoardErrors, OneThreadServingTwoSections) {
  const int line = t_.set("trigger", "thread", "imu");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "thread 'imu' serves both [imu] and [trigger]: each needs its own thread");
}

TEST_F(BoardErrors, ToolchainFileDoesNotExist) {
  const int line = t_.set("board", "toolchain", "toolchains/nope.cmake");
  EXPECT_ERROR(load(t_), line, "toolchain file 'toolchains/nope.cmake' does not exist");
}

TEST_F(BoardErrors, ToolchainForAnotherArchitecture) {
  project_.write_file("toolchains/arm.cmake",
                      "# CMAKE_SYSTEM_PROCESSOR in a comment\nset(CMAKE_SYSTEM_PROCESSOR arm)\n");
  t_.set("board", "arch", "aarch64");
  const int line = t_.set("board", "toolchain", "toolchains/arm.cmake");
  EXPECT_ERROR(load(t_), line,
               "builds for 'arm', but arch = aarch64 needs CMAKE_SYSTEM_PROCESSOR aarch64");
}

TEST_F(BoardErrors, NameMustMatchTheFolder) {
  const int line = t_.key("board", "name");
  EXPECT_ERROR(load(t_, "other"), line, "name 't' does not match the board folder 'other'");
}

TEST_F(BoardErrors, DebounceSwallowingTriggers) {
  const int line = t_.set("trigger", "debounce_us", "40000");
  EXPECT_ERROR(load(t_), line, "debounce_us 40000 is not below half the camera period");
}

TEST_F(BoardErrors, FilterClonesBelowTheWorstCase) {
  const int line = t_.set("filter", "max_clones", "9");
  EXPECT_ERROR(
      load(t_), line,
      "max_clones 9 is fewer than the worst case 10 = max_keyframes 5 + 5 triggers in flight");
}

TEST_F(BoardErrors, BarometerNoiseNeedsAnImuWithABarometer) {
  const int line = t_.add("filter", "baro_sigma_m = -0.3");
  EXPECT_ERROR(load(t_), line, "baro_sigma_m must be positive");
  t_.set("filter", "baro_sigma_m", "0.3");
  t_.set("imu", "model", "adis16470");
  EXPECT_ERROR(load(t_), line, "baro_sigma_m is set but the ADIS16470 has no barometer");
}

TEST_F(BoardErrors, CameraExtrinsicsAreALeverArmAndAUnitQuaternion) {
  const int p = t_.set("camera", "p_body_cam_m", "0.1, 0");
  EXPECT_ERROR(load(t_), p, "'p_body_cam_m' in [camera] needs 3 comma-separated numbers, got 2");
  t_.set("camera", "p_body_cam_m", "0.1, 0, 5cm");
  EXPECT_ERROR(load(t_), p, "expected a comma list of 3 decimal numbers in metres");
  t_.set("camera", "p_body_cam_m", "100, 0, 0");
  EXPECT_ERROR(load(t_), p, "p_body_cam_m puts the camera 100 m from the IMU, more than 1 m");
  t_.set("camera", "p_body_cam_m", "0.1, 0, 0");
  const int q = t_.set("camera", "q_body_cam_wxyz", "1, 1, 0, 0");
  EXPECT_ERROR(load(t_), q, "q_body_cam_wxyz has norm 1.41421356237, not a unit quaternion (w, x, y, z): normalize it");
  t_.set("camera", "q_body_cam_wxyz", "0.5, -0.5, 0.5");
  EXPECT_ERROR(load(t_), q, "'q_body_cam_wxyz' in [camera] needs 4 comma-separated numbers, got 3");
  t_.set("camera", "q_body_cam_wxyz", "0.5, -0.5, 0.5, -0.5");
  const int header = t_.remove("camera", "q_body_cam_wxyz");
  EXPECT_ERROR(load(t_), header, "missing key 'q_body_cam_wxyz' in [camera]");
}

TEST_F(BoardErrors, DevicesMustMatchTheHalPort) {
  const int port = t_.key("imu", "spi_device");
  auto e = load(t_);
  t_.set("board", "hal_port", "linux");
  e = load(t_);
  EXPECT_ERROR(
      e, port,
      "'spi_device = mock' in [imu]: expected /dev/spidev<bus>.<chip select> for hal_port = linux");
  t_.set("board", "hal_port", "mock");
  const int chip = t_.set("trigger", "gpio_chip", "gpiochip4");
  EXPECT_ERROR(load(t_), chip, "hal_port = mock runs on simulated devices, write 'mock'");
}

TEST_F(BoardErrors, CanBitRateAndDdsNames) {
  const int rate = t_.set("can", "bitrate_bps", "750000");
  const int peers = t_.set("dds", "peers", "10.0.0.300, ok-host");
  const int iface = t_.set("dds", "interface", "a-very-long-interface-name");
  const auto e = load(t_);
  EXPECT_ERROR(e, rate, "bitrate_bps 750000 is not a standard CAN bit rate");
  EXPECT_ERROR(e, peers, "peer '10.0.0.300' in [dds] is neither an IPv4 address nor a host name");
  EXPECT_ERROR(e, iface, "is not a network interface name");
  EXPECT_EQ(e.size(), 3u) << dump(e);
}

TEST_F(BoardErrors, SyntaxErrorsAreReportedAndReadingGoesOn) {
  const int no_eq = t_.add("imu", "just some words");
  const int bad_header = t_.add("can", "[broken");
  const int no_value = t_.add("dds", "domain_idx =");
  const auto e = load(t_);
  EXPECT_ERROR(
      e, no_eq,
      "cannot read 'just some words': expected '[section]', 'key = value' or a '# comment'");
  EXPECT_ERROR(e, bad_header, "section header without closing ']'");
  EXPECT_ERROR(e, no_value, "key 'domain_idx' has no value");
  EXPECT_EQ(e.size(), 3u) << "every error, not just the first:\n" << dump(e);
}

TEST_F(BoardErrors, KeyOutsideASectionAndWindowsLineEndings) {
  auto e = load_raw("name = x\n" + BoardText().str());
  EXPECT_ERROR(e, 1, "key 'name' outside any section: start with [board]");
  e = load_raw("# crlf\r\n" + BoardText().str());
  EXPECT_ERROR(e, 1, "Windows (CRLF) line ending");
}

TEST_F(BoardErrors, MissingFileAndOversizedFile) {
  auto e = errors_of(load_board(project_.root() / "boards" / "absent"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].line, 0);
  EXPECT_NE(e[0].message.find("no such file"), std::string::npos);
  e = load_raw(std::string(kMaxBoardFileBytes + 1, '#'));
  EXPECT_ERROR(e, 0, "more than a board file can be");
}

TEST_F(BoardErrors, MutatedFilesNeverCrashTheReader) {
  // Deterministic fuzzing: byte flips, line drops and duplications of the base board.
  std::mt19937 rng(20240613u);
  const std::string base = BoardText().str();
  int rejected = 0;
  for (int i = 0; i < 100; ++i) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text.erase(at, rng() % 40);
          break;
        case 2:
          text.insert(at, text.substr(rng() % text.size(), rng() % 40));
          break;
        default:
          text[at] = "=[]#,.\n 9-"[rng() % 11];
          break;
      }
    }
    const auto result = load_board(project_.write_board("t", text));
    if (const auto* errors = std::get_if<std::vector<BoardError>>(&result)) {
      ++rejected;
      for (const auto& error : *errors) {
        EXPECT_FALSE(error.message.empty());
        EXPECT_GE(error.line, 0);
      }
    }
  }
  EXPECT_GT(rejected, 60) << "most mutations must be caught";
}

}  // namespace
}  // namespace navbox::board::test
