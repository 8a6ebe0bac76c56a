// navbox-rt-sim: navbox-rt's process on the pc-sim board, its devices the
// simulated hardware of sim/pc_sim (the world lives inside the process, as in
// ArduPilot's SITL). Every RT thread counts its heap allocations after its
// start-up (the final report's allocations_after_start).
#include "rt_core/app/allocation_audit.hpp"
#include "rt_core/app/rt_process.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "sim/mission/mission.hpp"
#include "sim/pc_sim/pc_sim_rt_hardware.hpp"

int main(int argc, char** argv) {
  using namespace navbox;
  CLI::App app{std::string(app::kRtDescription) +
                   "\nThis is its simulation build for boards with hal_port = mock (boards/pc-sim): the simulated "
                   "world runs inside the process, and the real drivers read its simulated IMU over the mock SPI "
                   "bus, its camera exposures on a mock GPIO line and its autopilot on the mock CAN bus. Start the "
                   "simulated VO (navbox-vo --source sim) with the same --domain so that delta poses arrive.",
               "navbox-rt-sim"};
  app::RtOptions options;
  app::add_rt_options(app, options);
  app::PcSimCommandLine sim_options;
  app.add_option("--seed", sim_options.seed, "seed of the simulated world")->capture_default_str();
  app.add_option("--from", sim_options.from_s,
                 "start the thesis flight at S seconds (the default 16 is after the flip: its 900 deg/s roll "
                 "saturates the ADIS16407's +-300 deg/s gyros, and the driver rejects those samples; --from 0 flies "
                 "it to show that)")
      ->check(CLI::Range(0.0, 299.999))
      ->capture_default_str();
  app.add_option("--mission", sim_options.mission,
                 "instead of replaying the thesis flight, fly a mission closed loop: the control thread flies the "
                 "simulated quadrotor on the fusion's estimate through the autopilot link; the process ends when "
                 "the mission is done. Failure injection is for navbox-sim fly; here, kill navbox-vo to see the "
                 "failsafe")
      ->check(CLI::IsMember(sim::mission_names()));
  if (const auto exit_status = app::parse_command_line(app, argc, argv)) return *exit_status;
  app::set_allocation_counter(&executive::thread_allocation_count);
  app::PcSimRtHardware hardware(sim_options);
  return app::run_rt_process(options, hardware);
}
