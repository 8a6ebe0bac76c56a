// navbox-rt: the real-time process of the navigation box on a real board
// (rt_process.hpp); its devices are the board's Linux ports.
#include "rt_core/app/linux_hardware.hpp"
#include "rt_core/app/rt_process.hpp"

int main(int argc, char** argv) {
  CLI::App app{navbox::app::kRtDescription, "navbox-rt"};
  navbox::app::RtOptions options;
  navbox::app::add_rt_options(app, options);
  if (const auto exit_status = navbox::app::parse_command_line(app, argc, argv)) return *exit_status;
  navbox::app::LinuxHardware hardware;
  return navbox::app::run_rt_process(options, hardware);
}
