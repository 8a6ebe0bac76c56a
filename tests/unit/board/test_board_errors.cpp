// One test per validation rule of the board reader: each writes a bad board
// file to a temp project and checks the message and the line it names.
// The file-level errors (TOML syntax, misplaced tables, encodings, missing
// and mutated files) are in test_board_file_syntax.cpp.
#include "board_errors_fixture.hpp"

namespace navbox::board::test {
namespace {

TEST_F(BoardErrors, UnknownSectionWithDidYouMean) {
  const int line = t_.add("thread.link", "[imuu]");
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "unknown section [imuu] (did you mean 'imu'?)");
}

TEST_F(BoardErrors, ThreadSectionNeedsAName) {
  t_.append("[thread]");
  t_.append("priority = 80");
  const int line = t_.line_count();
  EXPECT_ERROR(load(t_), line,
               "'priority' in [thread] is not a thread: its keys belong in a [thread.<name>] "
               "section (e.g. [thread.imu])");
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
    formatted |= f.ends_with("/boards/t/board.toml:" + std::to_string(line) +
                             ":1: unknown key 'prio' in [thread.imu] (did you mean 'priority'?)");
  }
  EXPECT_TRUE(formatted) << dump(e);
  EXPECT_EQ(e.size(), 2u) << "no cascade of follow-up errors:\n" << dump(e);
}

TEST_F(BoardErrors, DuplicateKeyIsATomlError) {
  t_.append("cpu = 0");  // the file ends inside [thread.link]
  const int line = t_.line_count();
  const auto e = load(t_);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_ERROR(e, line,
               "cannot redefine existing string 'cpu'; each key and each [section] may appear "
               "only once: keep one");
  EXPECT_GT(e[0].column, 0);
}

TEST_F(BoardErrors, DuplicateSectionIsATomlError) {
  t_.append("[imu]");
  const int line = t_.line_count();
  t_.append("spi_mode = 3");
  const auto e = load(t_);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_TRUE(has_error_at(e, line, 1, "cannot redefine existing table 'imu'")) << dump(e);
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
  const int line = t_.set("imu", "spi_speed_hz", quoted("2MHz"));
  auto e = load(t_);
  EXPECT_ERROR(e, line,
               "'spi_speed_hz = \"2MHz\"' in [imu]: expected an integer in Hz, got a string; units "
               "belong in the key name, write the plain number");
  EXPECT_EQ(e.size(), 1u) << dump(e);
  t_.set("imu", "spi_speed_hz", "2MHz");  // not TOML at all
  e = load(t_);
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_TRUE(has_error_at(e, line, 16, "could not determine value type; a string needs quotes"))
      << dump(e);
}

TEST_F(BoardErrors, ValueOfTheWrongTomlType) {
  const int priority = t_.set("thread.imu", "priority", quoted("80"));
  const int stack = t_.set("thread.imu", "stack_bytes", "262144.0");
  const int period = t_.set("thread.imu", "period_s", "[0.001]");
  const int name = t_.set("board", "description", "42");
  const int scalar = t_.set("filter", "scalar", "true");
  const auto e = load(t_);
  EXPECT_ERROR(e, priority,
               "'priority = \"80\"' in [thread.imu]: expected an integer, got a string (a number "
               "has no quotes)");
  EXPECT_ERROR(e, stack,
               "'stack_bytes = 262144' in [thread.imu]: expected an integer in bytes, got a float");
  EXPECT_ERROR(e, period,
               "'period_s = [0.001]' in [thread.imu]: expected a decimal number in seconds, got an "
               "array");
  EXPECT_ERROR(e, name, "'description = 42' in [board]: expected a string in quotes, got an integer");
  EXPECT_ERROR(e, scalar, "'scalar = true' in [filter]: expected a string in quotes, got a boolean");
}

TEST_F(BoardErrors, ValueErrorsNameTheColumnOfTheValue) {
  const int line = t_.set("imu", "spi_mode", "7");
  const auto e = load(t_);
  EXPECT_TRUE(has_error_at(e, line, 12, "'spi_mode = 7' in [imu] is out of range 0..3")) << dump(e);
  bool formatted = false;
  for (const auto& error : e) {
    formatted |= format(error).ends_with("/boards/t/board.toml:" + std::to_string(line) +
                                         ":12: 'spi_mode = 7' in [imu] is out of range 0..3");
  }
  EXPECT_TRUE(formatted) << dump(e);
}

TEST_F(BoardErrors, IntegersOutOfTheirRange) {
  const int domain = t_.set("dds", "domain_id", "233");
  const int mode = t_.set("imu", "spi_mode", "-1");
  const auto e = load(t_);
  EXPECT_ERROR(e, domain, "'domain_id = 233' in [dds] is out of range 0..232");
  EXPECT_ERROR(e, mode, "'spi_mode = -1' in [imu] is out of range 0..3");
}

TEST_F(BoardErrors, NumberOfTheWrongType) {
  const int line = t_.set("thread.filter", "period_s", quoted("10ms"));
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "expected a decimal number in seconds, got a string; units belong in the key name");
  const int nan_line = t_.set("thread.control", "period_s", "nan");
  EXPECT_ERROR(load(t_), nan_line, "expected a decimal number in seconds, got nan");
  t_.set("thread.control", "period_s", "-inf");
  EXPECT_ERROR(load(t_), nan_line, "expected a decimal number in seconds, got -inf");
}

TEST_F(BoardErrors, UnknownWordWithDidYouMean) {
  const int line = t_.set("trigger", "edge", quoted("raising"));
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
  const int iso = t_.add("board", "isolated_cpus = [1, 5]");
  EXPECT_ERROR(load(t_), iso, "isolated cpu 5 does not exist on this board");
}

TEST_F(BoardErrors, RealTimeThreadMustBePinned) {
  const int line = t_.set("thread.filter", "cpu", quoted("any"));
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "'cpu = \"any\"' in [thread.filter]: a real-time thread must be pinned to one CPU");
  t_.set("thread.filter", "cpu", quoted("all"));
  EXPECT_ERROR(load(t_), line,
               "'cpu = \"all\"' in [thread.filter]: expected a CPU index (0, 1, ...) or \"any\", got "
               "a string");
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
  t_.set("board", "arch", quoted("aarch64"));
  t_.set("board", "toolchain", quoted("toolchains/a64.cmake"));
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
  t_.set("imu", "sample_clock", quoted("internal"));
  const int line = t_.key("imu", "sample_rate_hz");
  EXPECT_ERROR(
      load(t_), line,
      "sample_rate_hz 1000 exceeds the ADIS16407's internal sample clock (819.2 Hz at most; "
      "an external sample clock allows up to 1100 Hz)");
  t_.set("imu", "sample_clock", quoted("external"));
  t_.set("imu", "sample_rate_hz", "1200");
  t_.set("thread.imu", "period_s", "0.000833333333333333");
  EXPECT_ERROR(load(t_), line,
               "sample_rate_hz 1200 exceeds the ADIS16407's external sample clock limit (1100 Hz)");
}

TEST_F(BoardErrors, ImuRateTheInternalClockCannotGive) {
  t_.set("imu", "sample_clock", quoted("internal"));
  const int line = t_.set("imu", "sample_rate_hz", "700");
  EXPECT_ERROR(load(t_), line,
               "sample_rate_hz 700 is not a rate the ADIS16407's internal clock gives");
}

TEST_F(BoardErrors, ImuExternalClockUnsupportedOnTheAdis16470) {
  t_.set("imu", "model", quoted("adis16470"));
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
  t_.set("imu", "sample_clock", quoted("internal"));
  t_.set("imu", "sample_rate_hz", "102.4");
  t_.set("thread.imu", "period_s", "0.009765625");
  t_.set("thread.filter", "period_s", "0.01");
  e = load(t_);
  EXPECT_ERROR(e, speed, "limit of 300000 Hz at sample rates this low (low-power mode)");
}

TEST_F(BoardErrors, ThreadReferencedButNotDefined) {
  const int line = t_.set("filter", "thread", quoted("filtr"));
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "thread 'filtr' named in [filter] is not defined: add a [thread.filtr] section");
  EXPECT_ERROR(e, t_.section("thread.filter"),
               "[thread.filter] is not used by any section (did you mean 'filtr'?)");
}

TEST_F(BoardErrors, ThreadNameLongerThanLinuxKeeps) {
  t_.set("filter", "thread", quoted("filter_estimator"));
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
  const int line = t_.set("trigger", "thread", quoted("imu"));
  const auto e = load(t_);
  EXPECT_ERROR(e, line, "thread 'imu' serves both [imu] and [trigger]: each needs its own thread");
}

TEST_F(BoardErrors, ToolchainFileDoesNotExist) {
  const int line = t_.set("board", "toolchain", quoted("toolchains/nope.cmake"));
  EXPECT_ERROR(load(t_), line, "toolchain file 'toolchains/nope.cmake' does not exist");
}

TEST_F(BoardErrors, ToolchainForAnotherArchitecture) {
  project_.write_file("toolchains/arm.cmake",
                      "# CMAKE_SYSTEM_PROCESSOR in a comment\nset(CMAKE_SYSTEM_PROCESSOR arm)\n");
  t_.set("board", "arch", quoted("aarch64"));
  const int line = t_.set("board", "toolchain", quoted("toolchains/arm.cmake"));
  EXPECT_ERROR(load(t_), line,
               "builds for 'arm', but arch = aarch64 needs CMAKE_SYSTEM_PROCESSOR aarch64");
}

TEST_F(BoardErrors, VehicleFileMustExist) {
  const int line = t_.set("board", "vehicle", quoted("../vehicles/nope.toml"));
  const auto e = load(t_);
  EXPECT_ERROR(e, line,
               "vehicle file '../vehicles/nope.toml' (" +
                   (project_.root() / "boards/vehicles/nope.toml").string() +
                   ") does not exist: the path is relative to the board folder");
  ASSERT_EQ(e.size(), 1u) << dump(e);
  EXPECT_EQ(e[0].column, 11) << "the column of the value";
  EXPECT_EQ(e[0].file, (project_.root() / "boards/t/board.toml").string());
}

TEST_F(BoardErrors, VehicleFileIsAFileRelativeToTheBoardFolder) {
  int line = t_.set("board", "vehicle", quoted("../vehicles"));
  EXPECT_ERROR(load(t_), line, "vehicle file '../vehicles' (");
  EXPECT_ERROR(load(t_), line, ") is not a regular file");
  line = t_.set("board", "vehicle", quoted("/etc/hostname"));
  EXPECT_ERROR(load(t_), line, "name the vehicle file relative to the board folder");
  line = t_.set("board", "vehicle", "7");
  EXPECT_ERROR(load(t_), line, "'vehicle = 7' in [board]: expected a string in quotes, got an integer");
}

TEST_F(BoardErrors, RtBoardNamesItsVehicleACompanionNone) {
  const int header = t_.remove("board", "vehicle");
  EXPECT_ERROR(load(t_), header, "missing key 'vehicle' in [board]");
  BoardText companion;
  companion.set("board", "role", quoted("companion"));
  const int line = companion.key("board", "vehicle");
  EXPECT_ERROR(load(companion), line,
               "'vehicle' in [board] is not used on a companion board (role = companion)");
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
  t_.set("imu", "model", quoted("adis16470"));
  EXPECT_ERROR(load(t_), line, "baro_sigma_m is set but the ADIS16470 has no barometer");
}

TEST_F(BoardErrors, CameraExtrinsicsAreALeverArmAndAUnitQuaternion) {
  const int p = t_.set("camera", "p_body_cam_m", "[0.1, 0]");
  EXPECT_ERROR(load(t_), p, "'p_body_cam_m' in [camera] needs an array of 3 numbers, got 2");
  t_.set("camera", "p_body_cam_m", R"([0.1, 0, "5cm"])");
  EXPECT_ERROR(load(t_), p,
               "'p_body_cam_m = [0.1, 0, \"5cm\"]' in [camera]: expected an array of 3 decimal "
               "numbers in metres, got a string as element 3; units belong in the key name");
  t_.set("camera", "p_body_cam_m", "0.1");
  EXPECT_ERROR(load(t_), p,
               "'p_body_cam_m = 0.1' in [camera]: expected an array of 3 decimal numbers in "
               "metres, got a float");
  t_.set("camera", "p_body_cam_m", "[100, 0, 0]");
  EXPECT_ERROR(load(t_), p, "p_body_cam_m puts the camera 100 m from the IMU, more than 1 m");
  t_.set("camera", "p_body_cam_m", "[0.1, 0, 0]");
  const int q = t_.set("camera", "q_body_cam_wxyz", "[1, 1, 0, 0]");
  EXPECT_ERROR(load(t_), q, "q_body_cam_wxyz has norm 1.41421356237, not a unit quaternion (w, x, y, z): normalize it");
  t_.set("camera", "q_body_cam_wxyz", "[0.5, -0.5, 0.5]");
  EXPECT_ERROR(load(t_), q, "'q_body_cam_wxyz' in [camera] needs an array of 4 numbers, got 3");
  t_.set("camera", "q_body_cam_wxyz", "[0.5, -0.5, 0.5, -0.5, 0]");
  EXPECT_ERROR(load(t_), q, "'q_body_cam_wxyz' in [camera] needs an array of 4 numbers, got 5");
  t_.set("camera", "q_body_cam_wxyz", "[0.5, -0.5, 0.5, -0.5]");
  const int header = t_.remove("camera", "q_body_cam_wxyz");
  EXPECT_ERROR(load(t_), header, "missing key 'q_body_cam_wxyz' in [camera]");
}

TEST_F(BoardErrors, DevicesMustMatchTheHalPort) {
  const int port = t_.key("imu", "spi_device");
  auto e = load(t_);
  t_.set("board", "hal_port", quoted("linux"));
  e = load(t_);
  EXPECT_ERROR(e, port,
               "'spi_device = \"mock\"' in [imu]: expected /dev/spidev<bus>.<chip select> for "
               "hal_port = \"linux\"");
  t_.set("board", "hal_port", quoted("mock"));
  const int chip = t_.set("trigger", "gpio_chip", quoted("gpiochip4"));
  EXPECT_ERROR(load(t_), chip,
               "'gpio_chip = \"gpiochip4\"' in [trigger]: hal_port = \"mock\" runs on simulated "
               "devices, write \"mock\"");
}

TEST_F(BoardErrors, CanBitRateAndDdsNames) {
  const int rate = t_.set("can", "bitrate_bps", "750000");
  const int peers = t_.set("dds", "peers", R"(["10.0.0.300", "ok-host"])");
  const int iface = t_.set("dds", "interface", quoted("a-very-long-interface-name"));
  const auto e = load(t_);
  EXPECT_ERROR(e, rate, "bitrate_bps 750000 is not a standard CAN bit rate");
  EXPECT_ERROR(e, peers, "peer '10.0.0.300' in [dds] is neither an IPv4 address nor a host name");
  EXPECT_ERROR(e, iface, "is not a network interface name");
  EXPECT_EQ(e.size(), 3u) << dump(e);
}

}  // namespace
}  // namespace navbox::board::test
