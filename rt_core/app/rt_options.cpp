#include "rt_core/app/rt_options.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace navbox::app {

namespace {

constexpr const char* kUsage = R"(navbox-rt - the real-time process of the navigation box

usage: navbox-rt --board DIR [--duration S] [--best-effort] [--seed N] [--from S]
                 [--mission NAME] [--domain ID] [--loopback] [--json FILE] [--quiet]

  --board DIR      board folder with board.conf (e.g. boards/pc-sim)
  --duration S     stop after S seconds (default: on SIGINT/SIGTERM, or at the
                   end of the simulated 300 s flight on pc-sim)
  --best-effort    if SCHED_FIFO, CPU affinity or mlockall is refused, run
                   anyway with a warning (default: refuse to start)
  --seed N         pc-sim: seed of the simulated world (default 1)
  --from S         pc-sim: start the thesis flight at S seconds (default 16, after
                   the flip: its 900 deg/s roll saturates the ADIS16407's
                   +-300 deg/s gyros, and the driver rejects those samples;
                   --from 0 flies it to show that)
  --mission NAME   pc-sim: instead of replaying the thesis flight, fly a mission
                   closed loop: the control thread flies the simulated
                   quadrotor on the fusion's estimate through the autopilot
                   link (square, window, gusts, disturbance, hop); the process
                   ends when the mission is done. Failure injection is for
                   navbox-sim fly; here, kill navbox-vo to see the failsafe.
  --domain ID      DDS domain id (default: the board's)
  --loopback       DDS on 127.0.0.1 only with unicast discovery
  --json FILE      write the final report (per-thread execution times,
                   deadline misses, allocations after start-up, filter and
                   link counters, estimate error) as JSON
  --quiet          no health line each second

On pc-sim the simulated world runs inside navbox-rt; start the simulated VO
(navbox-vo --source sim) with the same --domain so that delta poses arrive.
Exit status: 0 done, 1 start-up failure (device, RT permissions, DDS),
2 bad command line or board file.
)";

bool parse_number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

}  // namespace

std::optional<RtOptions> parse_rt_options(int argc, char** argv, int& exit_code) {
  RtOptions o;
  auto fail = [&](const char* message, const char* arg) -> std::optional<RtOptions> {
    std::fprintf(stderr, "navbox-rt: %s%s%s\nTry 'navbox-rt --help'.\n", message, arg ? " " : "", arg ? arg : "");
    exit_code = 2;
    return std::nullopt;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      exit_code = 0;
      return std::nullopt;
    } else if (a == "--board") {
      const char* v = value();
      if (!v) return fail("--board needs a folder", nullptr);
      o.board_dir = v;
    } else if (a == "--duration") {
      const char* v = value();
      double d = 0.0;
      if (!v || !parse_number(v, d) || d <= 0.0) return fail("--duration needs a positive number of seconds, got", v ? v : "nothing");
      o.duration_s = d;
    } else if (a == "--seed") {
      const char* v = value();
      double d = 0.0;
      if (!v || !parse_number(v, d) || d < 0.0) return fail("--seed needs a non-negative integer, got", v ? v : "nothing");
      o.seed = std::uint64_t(d);
    } else if (a == "--from") {
      const char* v = value();
      double d = 0.0;
      if (!v || !parse_number(v, d) || d < 0.0 || d >= 300.0) return fail("--from needs a time in [0, 300) s, got", v ? v : "nothing");
      o.from_s = d;
    } else if (a == "--mission") {
      const char* v = value();
      if (!v) return fail("--mission needs a name, got", "nothing");
      o.mission = v;
    } else if (a == "--domain") {
      const char* v = value();
      double d = 0.0;
      if (!v || !parse_number(v, d) || d < 0.0 || d > 232.0) return fail("--domain needs an id in 0..232, got", v ? v : "nothing");
      o.domain_id = std::uint32_t(d);
    } else if (a == "--json") {
      const char* v = value();
      if (!v) return fail("--json needs a file name", nullptr);
      o.json_file = v;
    } else if (a == "--best-effort") {
      o.best_effort = true;
    } else if (a == "--loopback") {
      o.loopback = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      return fail("unknown option", argv[i]);
    }
  }
  if (o.board_dir.empty()) return fail("--board DIR is required (e.g. --board boards/pc-sim)", nullptr);
  return o;
}

}  // namespace navbox::app
