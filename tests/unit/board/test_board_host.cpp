// check_against_host(): a board checked against a machine, here a fake root
// (dev/, sys/) in a temp folder so that every outcome is reproducible.
#include <gtest/gtest.h>

#include "board_test_util.hpp"

namespace navbox::board::test {
namespace {

class BoardHost : public ::testing::Test {
 protected:
  BoardHost() {
    t_.set("board", "hal_port", quoted("linux"));
    t_.set("board", "cpu_count", "4");
    t_.add("board", "isolated_cpus = [3]");
    t_.set("imu", "spi_device", quoted("/dev/spidev1.0"));
    t_.set("imu", "data_ready_gpio_chip", quoted("gpiochip4"));
    t_.add("imu", "data_ready_gpio_line = 19");
    t_.set("trigger", "gpio_chip", quoted("gpiochip4"));
    t_.set("can", "interface", quoted("can0"));
    t_.set("dds", "interface", quoted("eth0"));
    t_.set("thread.imu", "cpu", "3");
    t_.set("thread.trigger", "cpu", "3");
    const auto result = load_board(project_.write_board("t", t_.str()));
    EXPECT_TRUE(std::holds_alternative<BoardConfig>(result)) << dump(errors_of(result));
    if (const auto* c = std::get_if<BoardConfig>(&result)) config_ = *c;
    host_.online_cpus = 4;
    host_.machine = "x86_64";
    host_.root = project_.root() / "host";
  }
  void make_machine_complete() {
    project_.write_file("host/dev/spidev1.0", "");
    project_.write_file("host/dev/gpiochip4", "");
    project_.write_file("host/sys/class/net/can0/type", "280\n");
    project_.write_file("host/sys/class/net/eth0/type", "1\n");
    project_.write_file("host/sys/devices/system/cpu/isolated", "3\n");
  }
  TempProject project_;
  BoardText t_;
  BoardConfig config_;
  HostFacts host_;
};

TEST_F(BoardHost, CompleteMachinePasses) {
  make_machine_complete();
  const auto e = check_against_host(config_, host_);
  EXPECT_TRUE(e.empty()) << dump(e);
}

TEST_F(BoardHost, MissingDevicesAndInterfacesAreNamed) {
  const auto e = check_against_host(config_, host_);
  EXPECT_TRUE(has_error(e, t_.key("imu", "spi_device"), "SPI device /dev/spidev1.0 does not exist"))
      << dump(e);
  EXPECT_TRUE(has_error(e, t_.key("imu", "data_ready_gpio_chip"),
                        "GPIO chip /dev/gpiochip4 does not exist"));
  EXPECT_TRUE(
      has_error(e, t_.key("trigger", "gpio_chip"), "GPIO chip /dev/gpiochip4 does not exist"));
  EXPECT_TRUE(has_error(e, t_.key("can", "interface"), "CAN interface can0 does not exist"));
  EXPECT_TRUE(
      has_error(e, t_.key("dds", "interface"), "network interface eth0 for DDS does not exist"));
  EXPECT_TRUE(has_error(e, t_.key("board", "isolated_cpus"),
                        "CPU 3 is not isolated on this machine: add isolcpus=3"));
}

TEST_F(BoardHost, InterfaceThatIsNotCan) {
  make_machine_complete();
  project_.write_file("host/sys/class/net/can0/type", "1\n");  // ARPHRD_ETHER
  const auto e = check_against_host(config_, host_);
  EXPECT_TRUE(has_error(e, t_.key("can", "interface"), "interface can0 is not a CAN interface"))
      << dump(e);
}

TEST_F(BoardHost, CpusThatAreNotOnline) {
  make_machine_complete();
  host_.online_cpus = 2;
  const auto e = check_against_host(config_, host_);
  EXPECT_TRUE(has_error(e, t_.key("thread.imu", "cpu"),
                        "cpu 3 of [thread.imu] is not online on this machine (2 CPUs "
                        "online)"))
      << dump(e);
  EXPECT_TRUE(
      has_error(e, t_.key("board", "cpu_count"), "cpu_count = 4 but only 2 CPUs are online"));
}

TEST_F(BoardHost, WrongArchitecture) {
  make_machine_complete();
  host_.machine = "armv7l";
  const auto e = check_against_host(config_, host_);
  EXPECT_TRUE(has_error(e, t_.key("board", "arch"), "arch = x86_64 but this machine is armv7l"))
      << dump(e);
}

TEST_F(BoardHost, MockPortChecksOnlyCpusAndDds) {
  const auto sim = std::get<BoardConfig>(load_board(fs::path(NAVBOX_BOARDS_DIR) / "pc-sim"));
  HostFacts host{.online_cpus = 2, .machine = "x86_64", .root = project_.root() / "host"};
  project_.write_file("host/sys/class/net/lo/type", "772\n");
  EXPECT_TRUE(check_against_host(sim, host).empty());
  host.machine = "aarch64";  // the simulation runs on any architecture
  EXPECT_TRUE(check_against_host(sim, host).empty());
  host.online_cpus = 1;
  EXPECT_FALSE(check_against_host(sim, host).empty());
}

}  // namespace
}  // namespace navbox::board::test
