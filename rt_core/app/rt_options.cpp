#include "rt_core/app/rt_options.hpp"

namespace navbox::app {

void add_rt_options(CLI::App& app, RtOptions& o) {
  app.add_option("--board", o.board_dir, "board folder (e.g. boards/overo-omap3730); navbox-board-check DIR checks it")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--duration", o.duration_s, "stop after S seconds (default: on SIGINT/SIGTERM, or when a simulated "
                                             "flight ends)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--best-effort", o.best_effort,
               "if SCHED_FIFO, CPU affinity or mlockall is refused, run anyway with a warning (default: refuse to "
               "start)");
  app.add_option("--domain", o.domain_id, "DDS domain id (default: the board's)")->check(CLI::Range(0, 232));
  app.add_flag("--loopback", o.loopback, "DDS on 127.0.0.1 only with unicast discovery");
  app.add_option("--json", o.json_file,
                 "write the final report (per-thread execution times, deadline misses, allocations after start-up, "
                 "filter and link counters, estimate error) as JSON");
  app.add_flag("--quiet", o.quiet, "no health line each second");
  app.footer("Exit status: 0 done, 1 start-up failure (device, RT permissions, DDS), 2 bad command line, board "
             "file or vehicle file (the board's [board] vehicle).");
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0
  }
  return std::nullopt;
}

}  // namespace navbox::app
