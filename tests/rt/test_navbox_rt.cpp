// navbox-rt on the pc-sim board as its users run it: a real navbox-vo
// process (--source sim) and navbox-rt talking over real Cyclone DDS on
// loopback, navbox-rt with the counting allocator. After >= 10 s of the
// thesis flight in real time: zero heap allocations in every RT thread after
// start-up, delta poses from the other process reached the filter and were
// used, and the estimate stayed with the truth.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#include "tests/rt/process_helpers.hpp"

namespace {

using namespace navbox::rt_test;

TEST(NavboxRt, RefusesABadBoardWithItsErrors) {
  const std::string err = ::testing::TempDir() + "/navbox_rt_bad_board.txt";
  const pid_t rt = spawn({NAVBOX_RT_PROBE, "--board", "/nonexistent/board"}, err);
  EXPECT_EQ(wait_exit(rt), 2);
  EXPECT_NE(read_file(err).find("/nonexistent/board"), std::string::npos) << read_file(err);
  const pid_t companion = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/companion-core2duo"}, err);
  EXPECT_EQ(wait_exit(companion), 2);
  EXPECT_NE(read_file(err).find("not an RT board"), std::string::npos) << read_file(err);
  const pid_t elsewhere = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/rpi-cm4"}, err);
  EXPECT_EQ(wait_exit(elsewhere), 2);
  EXPECT_NE(read_file(err).find("SPI device /dev/spidev4.0 does not exist"), std::string::npos) << read_file(err);
  EXPECT_NE(read_file(err).find("board 'rpi-cm4' does not fit this machine"), std::string::npos) << read_file(err);
}

/// boards/pc-sim with some `key = value` lines replaced (an empty value
/// removes the line), written to a folder of its own; returns that folder.
std::string pc_sim_variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& lines) {
  const std::string dir = ::testing::TempDir() + "/navbox_rt_" + name + "_" + std::to_string(getpid()) + "/pc-sim";
  std::filesystem::create_directories(dir);
  std::string board = read_file(NAVBOX_BOARDS "/pc-sim/board.conf");
  for (const auto& [key, value] : lines) {
    const auto at = board.find("\n" + key + " = ");
    EXPECT_NE(at, std::string::npos) << key;
    if (at == std::string::npos) continue;
    const auto end = board.find('\n', at + 1);
    if (value.empty()) board.erase(at + 1, end - at);
    else board.replace(at + 1, end - at - 1, key + " = " + value);
  }
  std::ofstream(dir + "/board.conf") << board;
  return dir;
}

/// navbox-rt on `board` for 8 s beside navbox-vo (domain 100 + (pid + offset) % 100);
/// its JSON report, empty if it did not exit cleanly.
std::string fly_8s_with_vo(const std::string& board, int domain_offset) {
  const std::string domain = std::to_string(100 + (getpid() + domain_offset) % 100);
  const std::string json = board + "/report.json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_PROBE, "--board", board, "--duration", "8",
                                                        "--domain", domain, "--loopback", "--quiet", "--best-effort",
                                                        "--json", json});
  EXPECT_EQ(run.rt, 0);
  return run.rt == 0 ? read_file(json) : std::string();
}

/// Every RT thread of the report ran, was counted, and allocated nothing after its start-up.
void expect_no_rt_allocations(const std::string& report) {
  const std::regex thread_re("\"(imu|trigger|filter|control|world)\": \\{\"steps\": ([0-9]+).*?\"allocations_after_start\": ([0-9]+), \"allocations_counted\": (true|false)");
  int threads = 0;
  for (std::sregex_iterator it(report.begin(), report.end(), thread_re), end; it != end; ++it, ++threads) {
    const auto& m = *it;
    SCOPED_TRACE(m[1].str());
    EXPECT_GT(std::stoull(m[2]), 0u) << "the thread ran";
    EXPECT_EQ(m[4].str(), "true") << "allocations were counted";
    EXPECT_EQ(std::stoull(m[3]), 0u) << "heap allocations in an RT thread after start-up";
  }
  EXPECT_EQ(threads, 5);
}

TEST(NavboxRt, SaysPlainlyWhenRealTimeIsRefusedAndRunsBestEffortOnlyWhenAsked) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to drop to an unprivileged user";
  if (!unprivileged_can_execute(NAVBOX_RT_PROBE)) {
    GTEST_SKIP() << "user nobody cannot reach " << NAVBOX_RT_PROBE << " (a private folder above it)";
  }
  const std::string domain = std::to_string(100 + (getpid() + 37) % 100);
  const std::string err = ::testing::TempDir() + "/navbox_rt_refused.txt";
  const pid_t strict = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--duration", "1", "--domain",
                              domain, "--loopback", "--quiet"}, err, true);
  EXPECT_EQ(wait_exit(strict), 1) << read_file(err);
  const std::string refused = read_file(err);
  EXPECT_TRUE(refused.find("mlockall") != std::string::npos || refused.find("SCHED_FIFO") != std::string::npos) << refused;
  EXPECT_NE(refused.find("--best-effort"), std::string::npos) << "the message must say how to run anyway";

  const pid_t relaxed = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--duration", "1", "--domain",
                               domain, "--loopback", "--quiet", "--best-effort"}, err, true);
  EXPECT_EQ(wait_exit(relaxed), 0) << read_file(err);
  EXPECT_NE(read_file(err).find("WARNING"), std::string::npos) << read_file(err);
}

TEST(NavboxRt, StopsCleanlyOnSigintAndSigterm) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const std::string domain = std::to_string(100 + (getpid() + 61 + sig) % 100);
    const std::string json = ::testing::TempDir() + "/navbox_rt_signal.json";
    std::remove(json.c_str());
    const pid_t rt = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--domain", domain, "--loopback",
                            "--quiet", "--best-effort", "--json", json});
    usleep(1'500'000);
    kill(rt, sig);
    EXPECT_EQ(wait_exit(rt), 0);
    EXPECT_NE(read_file(json).find("\"allocations_after_start\": 0"), std::string::npos) << "the report is written at the stop";
  }
}

TEST(NavboxRt, TheFlipSaturatesTheImuAndTheWatchdogTellsTheStateMachine) {
  // The thesis flip (12 s) rolls at up to 900 deg/s; the ADIS16407 measures
  // +-300 deg/s: the driver rejects the overrange samples and the watchdog
  // reports the IMU silent, then back.
  const std::string domain = std::to_string(100 + (getpid() + 71) % 100);
  const std::string err = ::testing::TempDir() + "/navbox_rt_flip.txt";
  const std::string json = ::testing::TempDir() + "/navbox_rt_flip.json";
  const pid_t rt = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--from", "11.5", "--duration", "2.5",
                          "--domain", domain, "--loopback", "--quiet", "--best-effort", "--json", json}, err);
  ASSERT_EQ(wait_exit(rt), 0) << read_file(err);
  const std::string report = read_file(json);
  EXPECT_GT(number_after(report, "samples_rejected"), 100.0) << report;
  // The chip flags them first: DIAG_STAT overrange, EA set on every word.
  EXPECT_GT(number_after(report, "diagnostic"), 100.0) << report;
  const std::string log = read_file(err);
  EXPECT_NE(log.find("watchdog: imu silent"), std::string::npos) << log;
  EXPECT_NE(log.find("watchdog: imu back"), std::string::npos) << log;
  EXPECT_NE(report.find("\"allocations_after_start\": 0"), std::string::npos);
}

TEST(NavboxRt, PcSimTenSecondsWithTheSimulatedVoOverDds) {
  const std::string domain = std::to_string(100 + getpid() % 100);
  const std::string json = ::testing::TempDir() + "/navbox_rt_" + domain + ".json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--duration",
                                                        "11", "--domain", domain, "--loopback", "--quiet",
                                                        "--best-effort", "--json", json});
  ASSERT_EQ(run.rt, 0);
  EXPECT_EQ(run.vo, 0) << "navbox-vo must exit cleanly on SIGTERM";

  const std::string report = read_file(json);
  ASSERT_FALSE(report.empty());
  expect_no_rt_allocations(report);
  // The simulated VO's delta poses crossed DDS and the filter used them.
  EXPECT_GT(number_after(report, "delta_poses_accepted"), 50.0);
  EXPECT_GT(number_after(report, "delta_pose_updates"), 50.0);
  // The ADIS16407's barometer (25 Hz) is fused after its 5 s datum.
  EXPECT_GT(number_after(report, "baro_updates"), 100.0);
  EXPECT_EQ(number_after(report, "rejected"), 0.0);
  // With odometry the position error stays at the VO's level (pure inertial
  // drift reaches about 1 m in 10 s with this IMU).
  EXPECT_GT(number_after(report, "samples"), 50.0);
  EXPECT_LT(number_after(report, "max_position_m"), 0.3);
}

// The board's [camera] mounts the simulated camera and gives the filter its
// extrinsics: with a camera looking down and off-centre (not the default
// forward camera), the delta poses still agree with the filter's model.
TEST(NavboxRt, PcSimFliesWithTheBoardsCameraMounting) {
  // camera x = body -y, y = body -x, z = body -z: 180 degrees about (1, -1, 0) / sqrt(2)
  const std::string board = pc_sim_variant("camera", {{"p_body_cam_m", "0.05, -0.04, -0.06"},
                                                      {"q_body_cam_wxyz", "0, 0.70710678, -0.70710678, 0"}});
  const std::string report = fly_8s_with_vo(board, 23);
  ASSERT_FALSE(report.empty());
  EXPECT_GT(number_after(report, "delta_pose_updates"), 30.0);
  EXPECT_EQ(number_after(report, "rejected"), 0.0);
  EXPECT_EQ(report.find("\"gate_outlier\""), std::string::npos) << "delta poses against the wrong extrinsics fail the gate";
  EXPECT_LT(number_after(report, "max_position_m"), 0.3);
  std::filesystem::remove_all(std::filesystem::path(board).parent_path());
}

// The rpi-cm4 board's IMU on the PC: the ADIS16470 driver against the
// simulated ADIS16470 (2000 SPS / 2 = 1 kHz, its data-sheet noise, no
// barometer), the full estimator against the VO process over DDS.
TEST(NavboxRt, PcSimFliesOnTheAdis16470) {
  const std::string board = pc_sim_variant("adis16470", {{"model", "adis16470"},
                                                         {"sample_clock", "internal"},
                                                         {"spi_speed_hz", "1000000"},
                                                         {"baro_sigma_m", ""}});
  const std::string report = fly_8s_with_vo(board, 41);
  ASSERT_FALSE(report.empty());
  expect_no_rt_allocations(report);
  EXPECT_GT(number_after(report, "samples_ok"), 7000.0);
  EXPECT_NE(report.find("\"part\": \"ADIS16470\""), std::string::npos);
  // A world tick that ran late (best effort on a shared host) leaves a data-ready
  // edge without a new sample: DATA_CNTR unchanged, rejected as stale. Nothing else.
  // Beyond 5 % of the samples, each must be explained by a world period the host
  // made it skip or overrun (a loaded CI machine).
  const double rejected = number_after(report, "samples_rejected");
  const auto world_at = report.find("\"world\": {");
  ASSERT_NE(world_at, std::string::npos);
  const std::string world = report.substr(world_at);
  const double world_late = number_after(world, "overruns") + number_after(world, "skipped_periods");
  EXPECT_LT(rejected, 0.05 * number_after(report, "samples_ok") + world_late);
  EXPECT_EQ(number_after(report, "stale"), rejected) << report.substr(report.find("\"imu\""), 400);
  EXPECT_EQ(number_after(report, "checksum"), 0.0);
  EXPECT_EQ(number_after(report, "baro_updates"), 0.0) << "the ADIS16470 has no barometer";
  EXPECT_GT(number_after(report, "delta_pose_updates"), 30.0);
  EXPECT_EQ(number_after(report, "rejected"), 0.0);
  EXPECT_LT(number_after(report, "max_position_m"), 0.3);
  std::filesystem::remove_all(std::filesystem::path(board).parent_path());
}

TEST(NavboxRt, PcSimFliesTheHopMissionClosedLoopOnItsOwnEstimate) {
  const std::string domain = std::to_string(100 + (getpid() + 7) % 100);
  const std::string json = ::testing::TempDir() + "/navbox_rt_hop_" + domain + ".json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--mission",
                                                        "hop", "--domain", domain, "--loopback", "--quiet",
                                                        "--best-effort", "--json", json});
  ASSERT_EQ(run.rt, 0);
  const std::string report = read_file(json);
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report.find("\"complete\": true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"states\": [\"preparation\", \"powered_off\", \"landed\", \"taking_off\", \"flying\", "
                        "\"landing\", \"landed\", \"powered_off\"]"),
            std::string::npos)
      << report;
  EXPECT_LE(number_after(report, "tracking_rms_m"), 0.10);
  EXPECT_LE(number_after(report, "touchdown_speed_mps"), 1.0);
  // The control thread flies through the whole mission without a heap allocation.
  const std::regex control_re("\"control\": \\{\"steps\": ([0-9]+).*?\"allocations_after_start\": ([0-9]+)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, control_re));
  EXPECT_GT(std::stoull(m[1]), 1000u);
  EXPECT_EQ(std::stoull(m[2]), 0u);
}

TEST(NavboxRt, KillingTheVoProcessInFlightEndsInAnEmergencyLanding) {
  const std::string domain = std::to_string(100 + (getpid() + 13) % 100);
  const std::string json = ::testing::TempDir() + "/navbox_rt_kill_" + domain + ".json";
  const pid_t vo = spawn({NAVBOX_VO, "--source", "sim", "--domain", domain, "--loopback", "--f", "14.6"});
  ASSERT_GT(vo, 0);
  const std::string log = ::testing::TempDir() + "/navbox_rt_kill_" + domain + ".log";
  const pid_t rt = spawn({NAVBOX_RT_PROBE, "--board", NAVBOX_BOARDS "/pc-sim", "--mission", "hop", "--domain", domain,
                          "--loopback", "--quiet", "--best-effort", "--json", json},
                         log);
  ASSERT_GT(rt, 0);
  // Kill the VO once the vehicle hovers (the hop hovers 3 s after its take-off).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (read_file(log).find("taking_off -> flying") == std::string::npos &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(vo, SIGKILL);
  (void)wait_exit(vo);
  const int rt_exit = wait_exit(rt);
  ASSERT_EQ(rt_exit, 0);
  const std::string report = read_file(json);
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report.find("\"failure\": \"odometry_lost\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"emergency_landing\", \"powered_off\"]"), std::string::npos) << report;
  EXPECT_LE(number_after(report, "touchdown_speed_mps"), 1.0);
}

}  // namespace
