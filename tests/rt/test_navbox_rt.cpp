// navbox-rt on the pc-sim board as its users run it: a real navbox-vo
// process (--source sim) and navbox-rt-sim (navbox-rt's process on the
// simulated hardware, counting the RT threads' allocations) talking over real
// Cyclone DDS on loopback. After >= 10 s of the
// thesis flight in real time: zero heap allocations in every RT thread after
// start-up, delta poses from the other process reached the filter and were
// used, and the estimate stayed with the truth.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#include "tests/common/dds_domain_lease.hpp"
#include "tests/rt/process_helpers.hpp"

namespace {

using namespace navbox::rt_test;

TEST(NavboxRt, RefusesABadBoardWithItsErrors) {
  const std::string err = ::testing::TempDir() + "/navbox_rt_bad_board.txt";
  for (const char* exe : {NAVBOX_RT, NAVBOX_RT_SIM}) {
    SCOPED_TRACE(exe);
    const pid_t rt = spawn({exe, "--board", "/nonexistent/board"}, err);
    EXPECT_EQ(wait_exit(rt), 2);
    EXPECT_NE(read_file(err).find("/nonexistent/board"), std::string::npos) << read_file(err);
    const pid_t companion = spawn({exe, "--board", NAVBOX_BOARDS "/companion-core2duo"}, err);
    EXPECT_EQ(wait_exit(companion), 2);
    EXPECT_NE(read_file(err).find("not an RT board"), std::string::npos) << read_file(err);
  }
  const pid_t elsewhere = spawn({NAVBOX_RT, "--board", NAVBOX_BOARDS "/rpi-cm4"}, err);
  EXPECT_EQ(wait_exit(elsewhere), 2);
  EXPECT_NE(read_file(err).find("SPI device /dev/spidev4.0 does not exist"), std::string::npos) << read_file(err);
  EXPECT_NE(read_file(err).find("board 'rpi-cm4' does not fit this machine"), std::string::npos) << read_file(err);
}

std::string pc_sim_variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& lines);

// The vehicle file the board names is read before anything starts: a bad one
// stops both builds with its file:line:column errors and exit status 2.
TEST(NavboxRt, RefusesABadVehicleFileWithItsErrors) {
  const std::string err = ::testing::TempDir() + "/navbox_rt_bad_vehicle.txt";
  const std::string board = pc_sim_variant("bad_vehicle", {});
  const std::string vehicle = board + "/../vehicles/thesis-quadrotor.toml";
  std::string text = read_file(vehicle);
  const auto at = text.find("\nmass_kg = 1.7 ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 1, std::string("mass_kg = 1.7").size(), "mass_kg = -1.7");
  std::ofstream(vehicle) << text;
  for (const char* exe : {NAVBOX_RT, NAVBOX_RT_SIM}) {
    SCOPED_TRACE(exe);
    const pid_t rt = spawn({exe, "--board", board, "--best-effort"}, err);
    EXPECT_EQ(wait_exit(rt), 2);
    const std::string e = read_file(err);
    EXPECT_NE(e.find("thesis-quadrotor.toml:14:11: 'mass_kg = -1.7' in [vehicle] is out of range (0, 1000] kg"),
              std::string::npos) << e;
    EXPECT_NE(e.find("the vehicle file of board 'pc-sim' has 1 error(s)"), std::string::npos) << e;
  }
}

// Each build flies only its own kind of board, and says which one to run.
TEST(NavboxRt, TheRealBuildRefusesTheSimulatedBoardAndTheSimulationBuildARealOne) {
  const std::string err = ::testing::TempDir() + "/navbox_rt_wrong_build.txt";
  const pid_t real = spawn({NAVBOX_RT, "--board", NAVBOX_BOARDS "/pc-sim", "--best-effort", "--quiet"}, err);
  EXPECT_EQ(wait_exit(real), 2);
  EXPECT_NE(read_file(err).find("run it with navbox-rt-sim"), std::string::npos) << read_file(err);
  const pid_t mission = spawn({NAVBOX_RT, "--board", NAVBOX_BOARDS "/pc-sim", "--mission", "square"}, err);
  EXPECT_EQ(wait_exit(mission), 2) << "navbox-rt has no simulated missions";
  EXPECT_NE(read_file(err).find("--mission"), std::string::npos) << read_file(err);
  const pid_t unknown = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--mission", "loop"}, err);
  EXPECT_EQ(wait_exit(unknown), 2);
  EXPECT_NE(read_file(err).find("square"), std::string::npos) << "the missions are listed: " << read_file(err);
}

/// boards/pc-sim with some `key = value` lines replaced (an empty value
/// removes the line), written to a folder of its own beside a copy of
/// boards/vehicles/; returns that folder.
std::string pc_sim_variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& lines) {
  const std::string dir = ::testing::TempDir() + "/navbox_rt_" + name + "_" + std::to_string(getpid()) + "/pc-sim";
  std::filesystem::create_directories(dir);
  std::string board = read_file(NAVBOX_BOARDS "/pc-sim/board.toml");
  for (const auto& [key, value] : lines) {
    const auto at = board.find("\n" + key + " = ");
    EXPECT_NE(at, std::string::npos) << key;
    if (at == std::string::npos) continue;
    const auto end = board.find('\n', at + 1);
    if (value.empty()) board.erase(at + 1, end - at);
    else board.replace(at + 1, end - at - 1, key + " = " + value);
  }
  std::ofstream(dir + "/board.toml") << board;
  // The vehicle file the board names, beside it as in boards/ (../vehicles/).
  std::filesystem::copy(NAVBOX_BOARDS "/vehicles", dir + "/../vehicles",
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  return dir;
}

/// navbox-rt-sim on `board` for 8 s beside navbox-vo (a domain of its own);
/// its JSON report, null if it did not exit cleanly.
nlohmann::json fly_8s_with_vo(const std::string& board) {
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string json = board + "/report.json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_SIM, "--board", board, "--duration", "8",
                                                        "--domain", domain, "--loopback", "--quiet", "--best-effort",
                                                        "--json", json});
  EXPECT_EQ(run.rt, 0);
  return run.rt == 0 ? read_report(json) : nlohmann::json();
}

/// Every RT thread of the report ran, was counted, and allocated nothing after its start-up.
void expect_no_rt_allocations(const nlohmann::json& report) {
  for (const char* name : {"imu", "trigger", "filter", "control", "world"}) {
    SCOPED_TRACE(name);
    const nlohmann::json& thread = report.at("threads").at(name);
    EXPECT_GT(thread.at("steps").get<std::uint64_t>(), 0u) << "the thread ran";
    EXPECT_TRUE(thread.at("allocations_counted").get<bool>()) << "allocations were counted";
    EXPECT_EQ(thread.at("allocations_after_start").get<std::uint64_t>(), 0u)
        << "heap allocations in an RT thread after start-up";
  }
}

TEST(NavboxRt, SaysPlainlyWhenRealTimeIsRefusedAndRunsBestEffortOnlyWhenAsked) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to drop to an unprivileged user";
  if (!unprivileged_can_execute(NAVBOX_RT_SIM)) {
    GTEST_SKIP() << "user nobody cannot reach " << NAVBOX_RT_SIM << " (a private folder above it)";
  }
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string err = ::testing::TempDir() + "/navbox_rt_refused.txt";
  const pid_t strict = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--duration", "1", "--domain",
                              domain, "--loopback", "--quiet"}, err, true);
  EXPECT_EQ(wait_exit(strict), 1) << read_file(err);
  const std::string refused = read_file(err);
  EXPECT_TRUE(refused.find("mlockall") != std::string::npos || refused.find("SCHED_FIFO") != std::string::npos) << refused;
  EXPECT_NE(refused.find("--best-effort"), std::string::npos) << "the message must say how to run anyway";

  const pid_t relaxed = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--duration", "1", "--domain",
                               domain, "--loopback", "--quiet", "--best-effort"}, err, true);
  EXPECT_EQ(wait_exit(relaxed), 0) << read_file(err);
  EXPECT_NE(read_file(err).find("WARNING"), std::string::npos) << read_file(err);
}

TEST(NavboxRt, StopsCleanlyOnSigintAndSigterm) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
    const std::string json = ::testing::TempDir() + "/navbox_rt_signal.json";
    std::remove(json.c_str());
    const pid_t rt = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--domain", domain, "--loopback",
                            "--quiet", "--best-effort", "--json", json});
    usleep(1'500'000);
    kill(rt, sig);
    EXPECT_EQ(wait_exit(rt), 0);
    expect_no_rt_allocations(read_report(json));  // the report is written at the stop
  }
}

TEST(NavboxRt, TheFlipSaturatesTheImuAndTheWatchdogTellsTheStateMachine) {
  // The thesis flip (12 s) rolls at up to 900 deg/s; the ADIS16407 measures
  // +-300 deg/s: the driver rejects the overrange samples and the watchdog
  // reports the IMU silent, then back.
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string err = ::testing::TempDir() + "/navbox_rt_flip.txt";
  const std::string json = ::testing::TempDir() + "/navbox_rt_flip.json";
  const pid_t rt = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--from", "11.5", "--duration", "2.5",
                          "--domain", domain, "--loopback", "--quiet", "--best-effort", "--json", json}, err);
  ASSERT_EQ(wait_exit(rt), 0) << read_file(err);
  const nlohmann::json report = read_report(json);
  EXPECT_GT(report.at("imu").at("samples_rejected").get<double>(), 100.0) << report;
  // The chip flags them first: DIAG_STAT overrange, EA set on every word.
  EXPECT_GT(report.at("imu").at("rejections").at("diagnostic").get<double>(), 100.0) << report;
  const std::string log = read_file(err);
  EXPECT_NE(log.find("watchdog: imu silent"), std::string::npos) << log;
  EXPECT_NE(log.find("watchdog: imu back"), std::string::npos) << log;
  expect_no_rt_allocations(report);
}

TEST(NavboxRt, PcSimTenSecondsWithTheSimulatedVoOverDds) {
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string json = ::testing::TempDir() + "/navbox_rt_" + domain + ".json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--duration",
                                                        "11", "--domain", domain, "--loopback", "--quiet",
                                                        "--best-effort", "--json", json});
  ASSERT_EQ(run.rt, 0);
  EXPECT_EQ(run.vo, 0) << "navbox-vo must exit cleanly on SIGTERM";

  const nlohmann::json report = read_report(json);
  ASSERT_TRUE(report.is_object());
  expect_no_rt_allocations(report);
  // The simulated VO's delta poses crossed DDS and the filter used them.
  EXPECT_GT(report.at("link").at("delta_poses_accepted").get<double>(), 50.0);
  EXPECT_GT(report.at("filter").at("delta_pose_updates").get<double>(), 50.0);
  // The ADIS16407's barometer (25 Hz) is fused after its 5 s datum.
  EXPECT_GT(report.at("filter").at("baro_updates").get<double>(), 100.0);
  EXPECT_EQ(report.at("link").at("rejected").get<double>(), 0.0);
  // With odometry the position error stays at the VO's level (pure inertial
  // drift reaches about 1 m in 10 s with this IMU).
  EXPECT_GT(report.at("estimate_error").at("samples").get<double>(), 50.0);
  EXPECT_LT(report.at("estimate_error").at("max_position_m").get<double>(), 0.3);
}

// The board's [camera] mounts the simulated camera and gives the filter its
// extrinsics: with a camera looking down and off-centre (not the default
// forward camera), the delta poses still agree with the filter's model.
TEST(NavboxRt, PcSimFliesWithTheBoardsCameraMounting) {
  // camera x = body -y, y = body -x, z = body -z: 180 degrees about (1, -1, 0) / sqrt(2)
  const std::string board = pc_sim_variant("camera", {{"p_body_cam_m", "[0.05, -0.04, -0.06]"},
                                                      {"q_body_cam_wxyz", "[0, 0.70710678, -0.70710678, 0]"}});
  const nlohmann::json report = fly_8s_with_vo(board);
  ASSERT_TRUE(report.is_object());
  EXPECT_GT(report.at("filter").at("delta_pose_updates").get<double>(), 30.0);
  EXPECT_EQ(report.at("link").at("rejected").get<double>(), 0.0);
  EXPECT_FALSE(report.at("filter_rejections").contains("gate_outlier"))
      << "delta poses against the wrong extrinsics fail the gate";
  EXPECT_LT(report.at("estimate_error").at("max_position_m").get<double>(), 0.3);
  std::filesystem::remove_all(std::filesystem::path(board).parent_path());
}

// The rpi-cm4 board's IMU on the PC: the ADIS16470 driver against the
// simulated ADIS16470 (2000 SPS / 2 = 1 kHz, its data-sheet noise, no
// barometer), the full estimator against the VO process over DDS.
TEST(NavboxRt, PcSimFliesOnTheAdis16470) {
  const std::string board = pc_sim_variant("adis16470", {{"model", "\"adis16470\""},
                                                         {"sample_clock", "\"internal\""},
                                                         {"spi_speed_hz", "1000000"},
                                                         {"baro_sigma_m", ""}});
  const nlohmann::json report = fly_8s_with_vo(board);
  ASSERT_TRUE(report.is_object());
  expect_no_rt_allocations(report);
  const nlohmann::json& imu = report.at("imu");
  EXPECT_GT(imu.at("samples_ok").get<double>(), 7000.0);
  EXPECT_EQ(imu.at("part"), "ADIS16470");
  // A world tick that ran late (best effort on a shared host) leaves a data-ready
  // edge without a new sample: DATA_CNTR unchanged, rejected as stale. Nothing else.
  // Beyond 5 % of the samples, each must be explained by a world period the host
  // made it skip or overrun (a loaded CI machine).
  const double rejected = imu.at("samples_rejected").get<double>();
  const nlohmann::json& world = report.at("threads").at("world");
  const double world_late = world.at("overruns").get<double>() + world.at("skipped_periods").get<double>();
  EXPECT_LT(rejected, 0.05 * imu.at("samples_ok").get<double>() + world_late);
  EXPECT_EQ(imu.at("rejections").at("stale").get<double>(), rejected) << imu;
  EXPECT_EQ(imu.at("rejections").at("checksum").get<double>(), 0.0);
  EXPECT_EQ(report.at("filter").at("baro_updates").get<double>(), 0.0) << "the ADIS16470 has no barometer";
  EXPECT_GT(report.at("filter").at("delta_pose_updates").get<double>(), 30.0);
  EXPECT_EQ(report.at("link").at("rejected").get<double>(), 0.0);
  EXPECT_LT(report.at("estimate_error").at("max_position_m").get<double>(), 0.3);
  std::filesystem::remove_all(std::filesystem::path(board).parent_path());
}

TEST(NavboxRt, PcSimFliesTheHopMissionClosedLoopOnItsOwnEstimate) {
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string json = ::testing::TempDir() + "/navbox_rt_hop_" + domain + ".json";
  const RunWithVo run = run_with_vo(NAVBOX_VO, domain, {NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--mission",
                                                        "hop", "--domain", domain, "--loopback", "--quiet",
                                                        "--best-effort", "--json", json});
  ASSERT_EQ(run.rt, 0);
  const nlohmann::json report = read_report(json);
  ASSERT_TRUE(report.is_object());
  const nlohmann::json& flight = report.at("flight");
  EXPECT_TRUE(flight.at("complete").get<bool>()) << flight;
  EXPECT_EQ(flight.at("states"), nlohmann::json({"preparation", "powered_off", "landed", "taking_off", "flying",
                                                  "landing", "landed", "powered_off"}));
  EXPECT_LE(flight.at("tracking_rms_m").get<double>(), 0.10);
  EXPECT_LE(flight.at("touchdown_speed_mps").get<double>(), 1.0);
  // The control thread flies through the whole mission without a heap allocation.
  const nlohmann::json& control = report.at("threads").at("control");
  EXPECT_GT(control.at("steps").get<std::uint64_t>(), 1000u);
  EXPECT_EQ(control.at("allocations_after_start").get<std::uint64_t>(), 0u);
}

TEST(NavboxRt, KillingTheVoProcessInFlightEndsInAnEmergencyLanding) {
  const navbox::test::DdsDomainLease lease;
  const std::string domain = lease.str();
  const std::string json = ::testing::TempDir() + "/navbox_rt_kill_" + domain + ".json";
  const pid_t vo = spawn({NAVBOX_VO, "--source", "sim", "--domain", domain, "--loopback", "--f", "14.6"});
  ASSERT_GT(vo, 0);
  const std::string log = ::testing::TempDir() + "/navbox_rt_kill_" + domain + ".log";
  const pid_t rt = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--mission", "hop", "--domain", domain,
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
  const nlohmann::json report = read_report(json);
  ASSERT_TRUE(report.is_object());
  const nlohmann::json& flight = report.at("flight");
  EXPECT_EQ(flight.at("failure"), "odometry_lost") << flight;
  const nlohmann::json& states = flight.at("states");
  ASSERT_GE(states.size(), 2u) << flight;
  EXPECT_EQ(states[states.size() - 2], "emergency_landing") << flight;
  EXPECT_EQ(states.back(), "powered_off") << flight;
  EXPECT_LE(flight.at("touchdown_speed_mps").get<double>(), 1.0);
}

}  // namespace
