// navbox-sim: the LR-INS estimation scenarios and the closed-loop missions of the
// thesis in virtual time.
#include <cstdio>
#include <exception>
#include <string>

#include "sim/scenarios/cli_args.hpp"
#include "sim/scenarios/commands.hpp"

namespace {

constexpr const char* kUsage = R"(navbox-sim - LR-INS scenarios of the thesis, in virtual time

usage:
  navbox-sim flight [--f HZ] [--delay S] [--seed N] [--duration S] [--filter-hz HZ]
                    [--no-gravity] [--no-fej] [--json FILE] [--plot FILE.png]
      Paper 3 §5.1 / Figs. 13-14: the 300 s flight (flip, slow square, random fast
      flight) with a keyframe delta-pose sensor at f Hz and delay d.
      Defaults: --f 9.5 --delay 0.1 --seed 1 --duration 300 --filter-hz 100.
      --no-fej: every Jacobian at the current estimate (the thesis' plain EKF)
      instead of first-estimate Jacobians for the unobservable yaw.
  navbox-sim montecarlo [--runs N] [--quick] [--threads N] [--duration S] [--json FILE] [--plot FILE.png]
      Paper 3 Fig. 15: RMSE over f = 15..1 Hz and delay = dt..1/f-dt (dt = 5 ms),
      N runs per cell (default 20) on all cores. --quick: a small grid.
  navbox-sim lr24h [--hours H] [--seed N] [--seeds K] [--rotation R] [--no-fej] [--json FILE] [--plot FILE.png]
      Paper 4 §4.1 / Table 1: landmark flight with reference switching, NEES and
      covariance bounds (default 24 h; the trend of the hourly 3 sigma maxima).
      --seeds K flies seeds N..N+K-1 on all cores and prints one row each.
      --rotation yaw|full|identity: the switch's rotation (Paper 4 §3.3; default yaw).
  navbox-sim precision [--hours H] [--seed N] [--rotation R] [--no-fej] [--json FILE]
      The landmark flight four ways: LR-UD float/double, naive dense EKF float/double.
  navbox-sim fly [--mission NAME] [--seed N] [--seeds N] [--no-observer] [--json FILE] [--plot FILE.png]
      Flight-control issue: a mission flown closed loop on the LR-INS estimate (simulated
      quadrotor, autopilot behind the mock CAN bus, the real autopilot-link driver).
      Missions: square, window, gusts, failsafe (odometry dies), failsafe-fusion (the
      fusion dies), disturbance (2 m/s^2 step, also run without the observer), switch
      (a reference switch in flight, compared with the same flight without it).
      --seeds N flies seeds N..N+N-1 and reports the worst; exit status 1 on any crash.

Progress goes to stderr, the summary to stdout.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  try {
    if (command == "flight") return navbox::sim::command_flight(argc, argv);
    if (command == "montecarlo") return navbox::sim::command_montecarlo(argc, argv);
    if (command == "lr24h") return navbox::sim::command_lr24h(argc, argv);
    if (command == "precision") return navbox::sim::command_precision(argc, argv);
    if (command == "fly") return navbox::sim::command_fly(argc, argv);
    std::fprintf(stderr, "navbox-sim: unknown command '%s' (see navbox-sim --help)\n", command.c_str());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "navbox-sim %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "navbox-sim %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
