// navbox-vo: the companion's visual odometry daemon. --source sim runs the
// simulated keyframe VO against navbox-rt-sim on pc-sim (sim_vo_daemon.hpp).
#include <csignal>
#include <cstdio>
#include <string>

#include "companion/vo/sim_vo_daemon.hpp"
#include "companion/vo/vo_options.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

}  // namespace

int main(int argc, char** argv) {
  navbox::vo::VoOptions options;
  std::string error;
  if (!navbox::vo::parse_vo_options(argc, argv, options, error)) {
    std::fprintf(stderr, "navbox-vo: %s\n", error.c_str());
    return 2;
  }
  if (options.help) {
    std::fputs(navbox::vo::vo_help().c_str(), stdout);
    return 0;
  }
  if (options.source == navbox::vo::VoSource::kCamera) {
    std::fprintf(stderr,
                 "navbox-vo: --source camera needs the stereo camera daemon, which this build does not "
                 "contain; use --source sim with navbox-rt-sim on pc-sim\n");
    return 2;
  }

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  navbox::vo::SimVoDaemon daemon(options);
  if (const auto s = daemon.open(); !s) {
    std::fprintf(
        stderr,
        "navbox-vo: cannot start DDS on domain %u: %s: %s (check --domain, CYCLONEDDS_URI, "
        "or try --loopback)\n",
        options.domain_id, s.what, daemon.error_detail());
    return 1;
  }
  std::fprintf(stderr, "navbox-vo: simulated VO on domain %u, line %u, delay %.3f s, %s\n",
               options.domain_id, options.line, double(options.sensor.delay_ns) * 1e-9,
               options.sensor.keyframes_enabled ? "keyframes" : "frame-to-frame");
  return daemon.run(g_stop);
}
