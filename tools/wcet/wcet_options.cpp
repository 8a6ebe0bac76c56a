#include "tools/wcet/wcet_options.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>

namespace navbox::wcet {

namespace {

constexpr const char* kDescription =
    "navbox-wcet measures the worst-case execution times of the LR-INS RT steps: it drives every RT step "
    "of the filter (strapdown, prediction, clone, marginalization, delta-pose update, PRF augmentation, "
    "reference switch, and the thesis' worst cycle) through its worst case at full capacity (99 states), "
    "many times, warm and with the caches flushed, and prints a Markdown table: min / median / p99 / max "
    "in us, instruction counts (perf counters, or callgrind where a virtual machine refuses them), a "
    "Cortex-A8 (OMAP3730 @ 1 GHz) estimate and the worst cycle against the 1 ms period. Build in Release "
    "for meaningful numbers. Progress goes to stderr. Exit status 0 when every step did what it claims "
    "(clone taken, update applied, ...) and allocated nothing, 1 otherwise, 2 on a bad command line.";

/// --llc-bytes: 0 (detect it) or at least 4096.
CLI::Validator llc_bytes_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t bytes = 0;
        if (!CLI::detail::lexical_cast(text, bytes)) return "'" + text + "' is not a byte count";
        return bytes == 0 || bytes >= 4096 ? std::string() : "must be at least 4096, got " + text;
      },
      "0 or >= 4096");
}

/// The command line's options, bound to `c`.
void add_options(CLI::App& app, Config& c) {
  app.add_option("--runs", c.runs, "timed runs per step and mode")->check(CLI::Range(1, 1000000));
  CLI::Option* is_float = app.add_flag("--float", c.is_float, "the filter in float");
  CLI::Option* is_double = app.add_flag("--double")->description("the filter in double (the default)");
  is_float->excludes(is_double);
  CLI::Option* warm = app.add_flag("--warm")->description("only warm runs (default: warm and cold)");
  CLI::Option* cold = app.add_flag("--cold")->description("only runs after a cache flush (default: warm and cold)");
  warm->excludes(cold);
  app.add_option("--imu-per-cycle", c.imu_per_cycle, "IMU samples per filter cycle (10: filter at 100 Hz)")
      ->check(CLI::Range(1, 100));
  app.add_option("--json", c.json_path, "write the report as JSON to FILE")->option_text("FILE");
  app.add_option("--markdown", c.markdown_path, "write the Markdown table to FILE (it goes to stdout anyway)")
      ->option_text("FILE");
  app.add_option("--cpu", c.cpu, "pin to CPU C (default: the last CPU this process may use)")
      ->option_text("C")
      ->default_str("");
  app.add_flag("--no-fifo")->description("do not try SCHED_FIFO for the timed sections");
  app.add_option("--fifo-priority", c.fifo_priority, "SCHED_FIFO priority")->check(CLI::Range(1, 99));
  CLI::Option* cold_split = app.add_flag(
      "--cold-split", c.cold_split,
      "also time each step after a flush and one untimed run on a copy of its state (code warm, its state "
      "cold): splits the cold penalty into code and data (a diagnostic table)");
  cold_split->excludes(warm);
  app.add_option("--llc-bytes", c.llc_bytes,
                 "last-level cache size to flush (default: from sysfs/sysconf); cold runs write a buffer of "
                 "2 N bytes before each run")
      ->option_text("N")
      ->default_str("")
      ->check(llc_bytes_check());
  app.add_option("--instructions-from", c.instructions_from,
                 "take instruction counts from F (written by a --callgrind run)")
      ->option_text("F");
  app.add_flag("--callgrind", c.callgrind,
               "count instructions under callgrind (no timing); run as valgrind --tool=callgrind "
               "--instr-atstart=no --collect-atstart=no --toggle-collect=navbox_wcet_measured "
               "--callgrind-out-file=OUT navbox-wcet --callgrind --callgrind-out OUT --counts-out F");
  app.add_option("--callgrind-out", c.callgrind_out, "the --callgrind-out-file given to valgrind")
      ->option_text("OUT");
  app.add_option("--counts-out", c.counts_out, "where --callgrind writes the counts (default OUT.counts)")
      ->option_text("F")
      ->default_str("");
}

/// The configuration from the parsed command line.
void finish(const CLI::App& app, Config& c, const char* exe) {
  c.exe = exe;
  if (app.count("--warm") > 0) c.cold = false;
  if (app.count("--cold") > 0) c.warm = false;
  c.fifo = app.count("--no-fifo") == 0;
  if (c.counts_out.empty()) c.counts_out = c.callgrind_out + ".counts";
}

}  // namespace

int parse_command_line(int argc, char** argv, Config& c) {
  CLI::App app(kDescription, "navbox-wcet");
  app.option_defaults()->always_capture_default();
  add_options(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "navbox-wcet: %s\nRun 'navbox-wcet --help' for the options.\n", e.what());
    return 2;
  }
  finish(app, c, argv[0]);
  return -1;
}

}  // namespace navbox::wcet
