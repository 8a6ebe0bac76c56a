// Board-versus-machine checks (see host_check.hpp).
#include "hal/board/host_check.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace navbox::board {
namespace {

/// Parses a kernel CPU list ("0-1,3", "" when none).
std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(
        std::remove_if(item.begin(), item.end(), [](char c) { return c == '\n' || c == ' '; }),
        item.end());
    if (item.empty()) continue;
    const auto dash = item.find('-');
    try {
      const int first = std::stoi(item.substr(0, dash));
      const int last = dash == std::string::npos ? first : std::stoi(item.substr(dash + 1));
      for (int c = first; c <= last && c - first < 4096; ++c) cpus.push_back(c);
    } catch (const std::exception&) {
      // Not a CPU list: treat as no isolated CPUs; the check below then names them.
    }
  }
  return cpus;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string_view arch_of_machine(std::string_view machine) {
  if (machine == "x86_64") return "x86_64";
  if (machine == "aarch64" || machine == "arm64") return "aarch64";
  if (machine.starts_with("armv7") || machine == "armv8l") return "armhf";
  return machine;
}

}  // namespace

HostFacts this_host(int online_cpus) {
  HostFacts facts;
  facts.online_cpus = online_cpus;
  utsname u{};
  if (uname(&u) == 0) facts.machine = u.machine;
  return facts;
}

std::vector<BoardError> check_against_host(const BoardConfig& config, int online_cpus) {
  return check_against_host(config, this_host(online_cpus));
}

std::vector<BoardError> check_against_host(const BoardConfig& c, const HostFacts& host) {
  ErrorSink errors(c.file.string());
  const auto where = [&](std::string_view section, std::string_view key) {
    return c.source.position(section, key);
  };
  const std::string here =
      " on this machine (" + std::to_string(host.online_cpus) + " CPUs online)";

  // A mock board runs wherever navbox builds; a linux board only on its own architecture.
  if (c.hal_port == HalPort::kLinux && !host.machine.empty() &&
      arch_of_machine(host.machine) != to_string(c.arch)) {
    errors.add(where("board", "arch"), "arch = " + std::string(to_string(c.arch)) +
                                          " but this machine is " + host.machine +
                                          ": run the check on the board it describes");
  }
  if (c.cpu_count > host.online_cpus) {
    errors.add(where("board", "cpu_count"), "cpu_count = " + std::to_string(c.cpu_count) +
                                               " but only " + std::to_string(host.online_cpus) +
                                               " CPUs are online" +
                                               " (offline CPUs, or the wrong board?)");
  }
  for (const ThreadConfig& t : c.threads) {
    if (t.cpu >= host.online_cpus) {
      errors.add(where("thread." + t.name, "cpu"), "cpu " + std::to_string(t.cpu) + " of [thread." +
                                                      t.name + "] is not online" + here);
    }
  }
  for (const DaemonConfig& d : c.daemons) {
    if (d.cpu >= host.online_cpus) {
      errors.add(where("daemon." + d.name, "cpu"), "cpu " + std::to_string(d.cpu) + " of [daemon." +
                                                      d.name + "] is not online" + here);
    }
  }

  const auto exists = [&](const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::exists(host.root / p.relative_path(), ec);
  };
  const auto net = [&](const std::string& name) {
    return std::filesystem::path("/sys/class/net") / name;
  };
  if (c.hal_port == HalPort::kLinux) {
    if (!c.isolated_cpus.empty()) {
      const std::vector<int> isolated =
          parse_cpu_list(read_text(host.root / "sys/devices/system/cpu/isolated"));
      for (const int cpu : c.isolated_cpus) {
        if (std::find(isolated.begin(), isolated.end(), cpu) == isolated.end()) {
          errors.add(where("board", "isolated_cpus"),
                     "CPU " + std::to_string(cpu) +
                         " is not isolated on this machine: add isolcpus=" + std::to_string(cpu) +
                         " to the kernel command line");
        }
      }
    }
    if (c.imu) {
      if (!exists(c.imu->spi_device)) {
        errors.add(where("imu", "spi_device"),
                   "SPI device " + c.imu->spi_device +
                       " does not exist: enable spidev for the bus in the device tree");
      }
      if (c.imu->data_ready && !exists("/dev/" + c.imu->data_ready->chip)) {
        errors.add(where("imu", "data_ready_gpio_chip"),
                   "GPIO chip /dev/" + c.imu->data_ready->chip +
                       " does not exist (gpiodetect lists the chips)");
      }
    }
    if (c.trigger && !exists("/dev/" + c.trigger->gpio_chip)) {
      errors.add(where("trigger", "gpio_chip"), "GPIO chip /dev/" + c.trigger->gpio_chip +
                                                   " does not exist (gpiodetect lists the chips)");
    }
    if (c.can) {
      if (!exists(net(c.can->interface))) {
        errors.add(where("can", "interface"),
                   "CAN interface " + c.can->interface +
                       " does not exist (ip link show; load the controller's driver)");
      } else {
        const std::string type =
            read_text(host.root / net(c.can->interface).relative_path() / "type");
        if (!type.empty() && type.substr(0, type.find('\n')) != "280") {  // ARPHRD_CAN
          errors.add(where("can", "interface"),
                     "interface " + c.can->interface + " is not a CAN interface");
        }
      }
    }
  }
  if (!exists(net(c.dds.interface))) {
    errors.add(where("dds", "interface"),
               "network interface " + c.dds.interface +
                   " for DDS does not exist on this machine (ip link show)");
  }
  return errors.take();
}

}  // namespace navbox::board
