// The boards in boards/ (every folder, found by globbing, so a new board is
// tested automatically), the parsed values of the base test board, companion
// boards, and the pieces of the reader (did-you-mean, ADIS limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "board_test_util.hpp"
#include "hal/board/adis_limits.hpp"
#include "hal/board/board_rules.hpp"
#include "hal/board/device_names.hpp"
#include "hal/board/did_you_mean.hpp"

namespace navbox::board::test {
namespace {

std::vector<fs::path> repo_boards() {
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(NAVBOX_BOARDS_DIR)) {
    // boards/vehicles/ holds vehicle files, not a board (tests/unit/vehicle_file).
    if (entry.is_directory() && fs::exists(entry.path() / "board.toml")) dirs.push_back(entry.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

TEST(BoardFiles, EveryBoardInTheRepositoryLoadsWithoutError) {
  const auto dirs = repo_boards();
  ASSERT_GE(dirs.size(), 4u) << "pc-sim, overo-omap3730, rpi-cm4, companion-core2duo at least";
  for (const fs::path& dir : dirs) {
    const auto result = load_board(dir);
    EXPECT_TRUE(std::holds_alternative<BoardConfig>(result)) << dir << ":\n"
                                                             << dump(errors_of(result));
    if (const auto* c = std::get_if<BoardConfig>(&result)) {
      EXPECT_EQ(c->name, dir.filename().string());
      EXPECT_FALSE(describe(*c).empty());
      // Own consistency: every RT thread has a CPU of the board, periodic ones a period.
      for (const ThreadConfig& t : c->threads) {
        EXPECT_LT(t.cpu, c->cpu_count) << dir << " " << t.name;
        EXPECT_GE(t.stack_bytes, min_stack_bytes(c->arch)) << dir << " " << t.name;
      }
      if (c->role == Role::kRt) {
        ASSERT_TRUE(c->imu && c->trigger && c->can && c->filter) << dir;
        EXPECT_EQ(c->vehicle, "../vehicles/thesis-quadrotor.toml") << dir;
        EXPECT_EQ(c->vehicle_file, dir.lexically_normal().parent_path() / "vehicles/thesis-quadrotor.toml")
            << dir;
      } else {
        EXPECT_TRUE(c->vehicle.empty() && c->vehicle_file.empty()) << dir;
      }
      if (c->role == Role::kRt) {
        EXPECT_GT(c->thread(c->imu->thread).priority, c->thread(c->trigger->thread).priority);
        EXPECT_GT(c->thread(c->trigger->thread).priority, c->thread(c->filter->thread).priority);
        EXPECT_GT(c->thread(c->filter->thread).priority, c->thread(c->can->thread).priority);
        EXPECT_EQ(c->thread(c->dds.thread).priority, 0);
        EXPECT_NEAR(c->thread(c->imu->thread).period_s * c->imu->sample_rate_hz, 1.0, 1e-9);
        EXPECT_GT(c->filter_hz(), 0.0);
      }
    }
  }
}

TEST(BoardFiles, RepositoryBoardsHaveTheExpectedShape) {
  const auto sim = std::get<BoardConfig>(load_board(fs::path(NAVBOX_BOARDS_DIR) / "pc-sim"));
  EXPECT_EQ(sim.hal_port, HalPort::kMock);
  EXPECT_EQ(sim.cpu_count, 2);
  EXPECT_DOUBLE_EQ(sim.thread("imu").period_s, 0.001);
  EXPECT_DOUBLE_EQ(sim.thread("control").period_s, 0.01);

  const auto overo =
      std::get<BoardConfig>(load_board(fs::path(NAVBOX_BOARDS_DIR) / "overo-omap3730"));
  EXPECT_EQ(overo.arch, Arch::kArmhf);
  EXPECT_EQ(overo.cpu_count, 1);
  EXPECT_EQ(overo.imu->spi_device, "/dev/spidev1.0");
  EXPECT_EQ(overo.toolchain_file.empty(), overo.toolchain == "host");

  const auto companion =
      std::get<BoardConfig>(load_board(fs::path(NAVBOX_BOARDS_DIR) / "companion-core2duo"));
  EXPECT_EQ(companion.role, Role::kCompanion);
  EXPECT_FALSE(companion.imu || companion.trigger || companion.can || companion.filter);
  EXPECT_EQ(companion.daemons.size(), 4u);
}

TEST(BoardFiles, BaseTestBoardParsesEveryField) {
  TempProject p;
  const auto result = load_board(p.write_board("t", std::string(kBaseBoard)));
  ASSERT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
  const auto& c = std::get<BoardConfig>(result);
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.role, Role::kRt);
  EXPECT_EQ(c.imu->model, ImuModel::kAdis16407);
  EXPECT_EQ(c.imu->spi_speed_hz, 2'000'000u);
  EXPECT_EQ(c.imu->sample_clock, SampleClock::kExternal);
  EXPECT_FALSE(c.imu->data_ready.has_value());
  EXPECT_EQ(c.trigger->gpio_lines, std::vector<unsigned>{0});
  EXPECT_DOUBLE_EQ(c.trigger->camera_rate_hz, 14.6);
  EXPECT_EQ(c.can->bitrate_bps, 1'000'000u);
  EXPECT_EQ(c.dds.peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(c.filter->max_clones, 12);
  EXPECT_DOUBLE_EQ(c.filter_hz(), 100.0);
  ASSERT_TRUE(c.camera.has_value());
  EXPECT_EQ(c.camera->p_body_cam_m, (std::array<double, 3>{0.1, 0.0, 0.0}));
  EXPECT_EQ(c.camera->q_body_cam_wxyz, (std::array<double, 4>{0.5, -0.5, 0.5, -0.5}));
  const ThreadConfig& imu = c.thread("imu");
  EXPECT_EQ(imu.priority, 80);
  EXPECT_EQ(imu.cpu, 1);
  EXPECT_EQ(imu.stack_bytes, 262144u);
  EXPECT_EQ(c.thread("link").cpu, -1);
  EXPECT_EQ(c.thread("trigger").period_s, 0.0);
  EXPECT_EQ(c.find_thread("nope"), nullptr);
  EXPECT_THROW((void)c.thread("nope"), std::out_of_range);
  EXPECT_EQ(c.source.line("thread.imu", "priority"), BoardText().key("thread.imu", "priority"));
  EXPECT_EQ(c.source.position("thread.imu", "priority").column, 12);
  EXPECT_EQ(c.source.position("thread.imu").line, BoardText().section("thread.imu"));
  const std::vector<std::string> thread_order = {"imu", "trigger", "filter", "control", "link"};
  std::vector<std::string> names;
  for (const ThreadConfig& t : c.threads) names.push_back(t.name);
  EXPECT_EQ(names, thread_order) << "threads in file order";

  const hal::RtThreadAttributes a = rt_attributes(imu);
  EXPECT_STREQ(a.name, "imu");
  EXPECT_EQ(a.priority, 80);
  EXPECT_EQ(a.cpu, 1);
  EXPECT_EQ(a.stack_bytes, 262144u);
}

TEST(BoardFiles, DataReadyLineAndListsAndCommentsAreRead) {
  TempProject p;
  BoardText t;
  t.set("imu", "data_ready_gpio_chip", quoted("mock"));
  t.add("imu", "data_ready_gpio_line = 7   # DIO1");
  t.set("trigger", "gpio_lines", "[3, 4]  # two lines");
  t.set("filter", "max_clones", "15");  // two lines trigger: 5 + 2 x 5
  const auto result = load_board(p.write_board("t", t.str()));
  ASSERT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
  const auto& c = std::get<BoardConfig>(result);
  ASSERT_TRUE(c.imu->data_ready);
  EXPECT_EQ(c.imu->data_ready->chip, "mock");
  EXPECT_EQ(c.imu->data_ready->line, 7u);
  EXPECT_EQ(c.trigger->gpio_lines, (std::vector<unsigned>{3, 4}));
}

TEST(BoardFiles, CompanionBoardNeedsNoImuTriggerCanOrFilter) {
  TempProject p;
  const std::string text = R"([board]
name = "c"
description = "companion"
role = "companion"
arch = "x86_64"
toolchain = "host"
cpu_count = 2
hal_port = "linux"

[dds]
domain_id = 3
interface = "eth0"
peers = []

[daemon.vo]
cpu = 1
nice = -5
)";
  const auto result = load_board(p.write_board("c", text));
  ASSERT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
  const auto& c = std::get<BoardConfig>(result);
  EXPECT_EQ(c.dds.domain_id, 3);
  EXPECT_TRUE(c.dds.peers.empty());
  ASSERT_EQ(c.daemons.size(), 1u);
  EXPECT_EQ(c.daemons[0].nice, -5);
}

TEST(BoardFiles, CompanionBoardMustNotCarryRtSections) {
  TempProject p;
  BoardText t;
  t.set("board", "role", quoted("companion"));
  const auto errors = errors_of(load_board(p.write_board("t", t.str())));
  EXPECT_TRUE(has_error(errors, t.section("imu"), "[imu] is not used on a companion board"))
      << dump(errors);
  EXPECT_TRUE(has_error(errors, t.section("filter"), "[filter] is not used on a companion board"));
}

TEST(BoardFiles, ToolchainIsResolvedFromTheProjectRoot) {
  TempProject p;
  p.write_file("toolchains/x.cmake",
               "set(CMAKE_SYSTEM_NAME Linux)\nset(CMAKE_SYSTEM_PROCESSOR aarch64)\n");
  BoardText t;
  t.set("board", "arch", quoted("aarch64"));
  t.set("board", "toolchain", quoted("toolchains/x.cmake"));
  const auto result = load_board(p.write_board("t", t.str()));
  ASSERT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
  EXPECT_EQ(std::get<BoardConfig>(result).toolchain, "toolchains/x.cmake");
}

TEST(BoardFiles, InlineTablesAndDottedKeysAreTomlToo) {
  TempProject p;
  BoardText t;
  t.remove_section("camera");
  t.remove_section("thread.link");
  const std::string text =
      "camera = { p_body_cam_m = [0.1, 0, 0], q_body_cam_wxyz = [1, 0, 0, 0] }\n" + t.str() +
      "[thread]\nlink.priority = 0\nlink.cpu = \"any\"\nlink.stack_bytes = 262144\n";
  const auto result = load_board(p.write_board("t", text));
  ASSERT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
  const auto& c = std::get<BoardConfig>(result);
  EXPECT_EQ(c.camera->q_body_cam_wxyz, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(c.thread("link").cpu, -1);
}

TEST(DidYouMean, SuggestsTyposAndAbbreviationsOnly) {
  const std::string_view keys[] = {"priority", "cpu", "stack_bytes", "period_s"};
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_name("prio", keys), "priority");
  EXPECT_EQ(closest_name("stack_byte", keys), "stack_bytes");
  EXPECT_EQ(closest_name("cpus", keys), "cpu");
  EXPECT_EQ(closest_name("period", keys), "period_s");
  EXPECT_FALSE(closest_name("colour", keys).has_value());
  EXPECT_EQ(did_you_mean("zzzzzz", keys), "");
}

TEST(DeviceNames, LinuxNamesAreRecognised) {
  EXPECT_TRUE(is_spidev("/dev/spidev1.0"));
  EXPECT_FALSE(is_spidev("/dev/spidev1"));
  EXPECT_FALSE(is_spidev("/dev/spidevA.0"));
  EXPECT_TRUE(is_gpiochip("gpiochip4"));
  EXPECT_FALSE(is_gpiochip("gpiochip"));
  EXPECT_TRUE(is_interface_name("can0"));
  EXPECT_FALSE(is_interface_name("sixteen-chars-ab"));
  EXPECT_FALSE(is_interface_name("eth 0"));
  EXPECT_TRUE(is_peer("192.168.10.2"));
  EXPECT_TRUE(is_peer("companion.local"));
  EXPECT_FALSE(is_peer("192.168.10"));
  EXPECT_FALSE(is_peer("1.2.3.256"));
  EXPECT_FALSE(is_peer("-bad.host"));
}

TEST(AdisLimits, InternalDividersFollowTheDataSheets) {
  const AdisLimits& a7 = adis_limits(ImuModel::kAdis16407);
  EXPECT_EQ(internal_divider(a7, 819.2), 2);
  EXPECT_EQ(internal_divider(a7, 102.4), 16);
  EXPECT_FALSE(internal_divider(a7, 1638.4).has_value())
      << "N_S = 0 is above the 819.2 SPS maximum";
  EXPECT_FALSE(internal_divider(a7, 1000.0).has_value());
  const AdisLimits& a70 = adis_limits(ImuModel::kAdis16470);
  EXPECT_EQ(internal_divider(a70, 2000.0), 1);
  EXPECT_EQ(internal_divider(a70, 1000.0), 2);
  EXPECT_FALSE(internal_divider(a70, 1500.0).has_value());
}

}  // namespace
}  // namespace navbox::board::test
