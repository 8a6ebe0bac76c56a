// Parsing of navbox-latency's command line (see latency_options.hpp).
#include "latency_options.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <CLI/CLI.hpp>

namespace navbox::latency {
namespace {

long long integer(const std::string& option, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end == text.c_str() || *end != '\0' || v < lo || v > hi) {
    throw std::invalid_argument("option " + option + " expects an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got '" + text + "'");
  }
  return v;
}

std::vector<int> cpu_list(const std::string& text) {
  // "2", "0,3", "3-5,0"
  std::vector<int> cpus;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      cpus.push_back(static_cast<int>(integer("-a", item, 0, 4095)));
    } else {
      const auto a = integer("-a", item.substr(0, dash), 0, 4095);
      const auto b = integer("-a", item.substr(dash + 1), 0, 4095);
      if (b < a) throw std::invalid_argument("option -a: range '" + item + "' runs backwards");
      for (auto c = a; c <= b; ++c) cpus.push_back(static_cast<int>(c));
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return cpus;
}

}  // namespace

double parse_duration_s(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("option -D expects a duration such as 30, 30s, 5m, 1h");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  double scale = 1;
  const std::string suffix = end;
  if (suffix.empty() || suffix == "s") {
    scale = 1;
  } else if (suffix == "m") {
    scale = 60;
  } else if (suffix == "h") {
    scale = 3600;
  } else if (suffix == "d") {
    scale = 86400;
  } else {
    throw std::invalid_argument("option -D: unknown unit in '" + text + "' (use s, m, h or d)");
  }
  if (end == text.c_str() || !(v > 0)) {
    throw std::invalid_argument("option -D expects a positive duration such as 30, 30s, 5m, 1h; got '" + text + "'");
  }
  return v * scale;
}

namespace {

constexpr const char* kDescription =
    "navbox-latency measures the wake-up latency of periodic RT threads built from navbox's own executive "
    "(PosixRtThread + PeriodicTimer + DeadlineMonitor over the Linux clock), with cyclictest's options and "
    "output formats so that the two compare line by line; it can generate the thesis load (Paper 3 sec. 3.2) "
    "and run an LR-INS filter beside the measuring threads, and it draws -h histogram files as a PNG like the "
    "thesis' Fig. 6. The thesis' invocation: navbox-latency -t 4 -p 75 -h 500 -i 1000 -D 1h --load -m";

/// "all" (the option given without a value) or what CLI11 parsed.
constexpr const char* kWithoutValue = "all";

/// The options kept as text by CLI11 and turned into LatencyOptions after it ran.
struct TextOptions {
  std::string threads, cpus, duration, load_only;
  std::vector<std::string> plot_inputs;
};

CLI::Validator duration_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          (void)parse_duration_s(text);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "TIME");
}

CLI::Validator thread_count_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text == kWithoutValue) return std::string();
        try {
          (void)integer("-t", text, 1, 1024);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "");
}

CLI::Validator cpu_list_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text == kWithoutValue) return std::string();
        try {
          (void)cpu_list(text);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "");
}

void add_latency_options(CLI::App& app, LatencyOptions& o, TextOptions& t) {
  app.set_help_flag("--help", "this text (-? too)");  // -h is cyclictest's histogram
  app.option_defaults()->always_capture_default();
  app.add_option("-t,--threads", t.threads, "threads (without NUM: one per online CPU; default 1)")
      ->option_text("[NUM]")
      ->expected(0, 1)
      ->default_str(kWithoutValue)
      ->check(thread_count_check());
  app.add_option("-p,--priority", o.priority, "SCHED_FIFO priority of the threads (1..99; 0, the default: SCHED_OTHER)")
      ->option_text("PRIO")
      ->check(CLI::Range(0, 99));
  app.add_option("-i,--interval", o.interval_us, "interval of thread 0 [us] (default 1000)")
      ->option_text("US")
      ->check(CLI::Range(std::int64_t{100}, std::int64_t{10'000'000}));
  app.add_option("-d,--distance", o.distance_us, "interval distance between threads without -h [us] (default 500)")
      ->option_text("US")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{10'000'000}));
  app.add_option("-l,--loops", o.loops, "cycles per thread (default 0: endless)")
      ->option_text("LOOPS")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1'000'000'000'000}));
  app.add_option("-D,--duration", t.duration, "run time: seconds, or with m/h/d suffix (30, 5m, 1h)")
      ->option_text("TIME")
      ->check(duration_check());
  CLI::Option* histogram =
      app.add_option("-h,--histogram", o.histogram_us, "print a latency histogram up to US microseconds after the run")
          ->option_text("US")
          ->check(CLI::Range(1, 1'000'000));
  app.add_option("-a,--affinity", t.cpus, "pin thread N to CPU N, or to CPUSET round robin (2, 0,3, 3-5,0)")
      ->option_text("[CPUSET]")
      ->expected(0, 1)
      ->default_str(kWithoutValue)
      ->check(cpu_list_check());
  app.add_flag("-m,--mlockall", o.mlockall, "mlockall(MCL_CURRENT|MCL_FUTURE)");
  app.add_flag("-q,--quiet", o.quiet, "print only the summary at the end");
  app.add_option("--json", o.json_path,
                 "write the results as JSON to FILE (cyclictest's layout plus navbox's DeadlineMonitor figures)")
      ->option_text("FILE");
  app.add_option("--histfile", o.histfile, "write the -h histogram to FILE instead of stdout")
      ->option_text("FILE")
      ->needs(histogram);
  app.add_flag("--default-system", o.default_system, "do not set /dev/cpu_dma_latency to 0 (cyclictest's option)");
  app.add_flag("--strict", o.strict,
               "fail if SCHED_FIFO, affinity or mlockall is refused (default: run anyway and say what the system refused)");
  app.add_flag("--load", o.load,
               "generate the thesis load (Paper 3 sec. 3.2: file-system traversal, whetstone FPU, 819 Hz device "
               "polling) in child processes while measuring");
  app.add_option("--load-fpu", o.load_fpu, "whetstone processes of the load (default 1)")
      ->option_text("N")
      ->check(CLI::Range(0, 64));
  app.add_option("--load-only", t.load_only, "generate that load for TIME and exit (to load another tool)")
      ->option_text("TIME")
      ->check(duration_check());
  app.add_flag("--with-filter", o.with_filter,
               "also run an LR-INS filter (LrIns<double>, clone slots nearly full) in its own thread while the "
               "threads measure");
  app.add_option("--filter-rate", o.filter_rate_hz,
                 "0 (default): the filter runs flat out, a whole CPU, as SCHED_OTHER; HZ > 0: in real time, one cycle per "
                 "1/HZ s (navbox-rt: 100), as SCHED_FIFO one below -p")
      ->option_text("HZ")
      ->check(CLI::Range(0, 1000));
  app.add_option("--filter-priority", o.filter_priority,
                 "the filter thread's priority (0: SCHED_OTHER; a flat-out SCHED_FIFO thread is throttled by the "
                 "kernel's sched_rt_runtime_us and starves its CPU: avoid)")
      ->option_text("P")
      ->default_str("")
      ->check(CLI::Range(0, 99));
  CLI::Option* plot_input = app.add_option("--plot-input", t.plot_inputs,
                                           "a -h histogram file (navbox-latency's or cyclictest's) for --plot; "
                                           "give it once per file")
                                ->option_text("FILE[:LABEL]")
                                ->expected(1);
  app.add_option("--plot", o.plot_path,
                 "draw the --plot-input histograms as a PNG like the thesis' Fig. 6 with "
                 "tools/latency/plot_latency.py (python3-matplotlib; the data go beside it as "
                 "*_histograms.csv and *_histograms.json), and exit; exit status 2 when the figure cannot be drawn")
      ->option_text("PNG")
      ->needs(plot_input);
}

/// The options CLI11 kept as text, turned into their values.
void finish(const CLI::App& app, LatencyOptions& o, const TextOptions& t) {
  if (app.count("-t") > 0) o.threads = t.threads == kWithoutValue ? -1 : static_cast<int>(integer("-t", t.threads, 1, 1024));
  if (app.count("-a") > 0) {
    if (t.cpus == kWithoutValue) {
      o.affinity_all = true;
    } else {
      o.cpus = cpu_list(t.cpus);
    }
  }
  if (!t.duration.empty()) o.duration_s = parse_duration_s(t.duration);
  if (!t.load_only.empty()) o.load_only_s = parse_duration_s(t.load_only);
  for (const std::string& v : t.plot_inputs) {
    const std::size_t colon = v.find(':');
    o.plot_inputs.push_back({v.substr(0, colon), colon == std::string::npos ? "" : v.substr(colon + 1)});
  }
}

}  // namespace

LatencyOptions parse_latency_options(int argc, char** argv) {
  LatencyOptions o;
  std::vector<const char*> args;  // cyclictest's -? is --help
  for (int i = 0; i < argc; ++i) {
    if (i > 0) o.command_line += ' ';
    o.command_line += argv[i];
    args.push_back(std::string_view(argv[i]) == "-?" ? "--help" : argv[i]);
  }
  TextOptions t;
  CLI::App app(kDescription, "navbox-latency");
  add_latency_options(app, o, t);
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp&) {
    o.help = true;
    return o;
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string(e.what()) + "\nRun 'navbox-latency --help' for the options.");
  }
  finish(app, o, t);
  return o;
}

std::string latency_usage() {
  LatencyOptions o;
  TextOptions t;
  CLI::App app(kDescription, "navbox-latency");
  add_latency_options(app, o, t);
  return app.help();
}

}  // namespace navbox::latency
