// Parsing of navbox-latency's command line (see latency_options.hpp).
#include "latency_options.hpp"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace navbox::latency {
namespace {

bool is_number(const char* s) {
  if (s == nullptr || *s == '\0') return false;
  for (const char* c = s; *c != '\0'; ++c) {
    if (!std::isdigit(static_cast<unsigned char>(*c))) return false;
  }
  return true;
}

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

LatencyOptions parse_latency_options(int argc, char** argv) {
  LatencyOptions o;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) o.command_line += ' ';
    o.command_line += argv[i];
  }
  bool threads_per_cpu = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    auto value = [&]() -> std::string {
      if (next == nullptr) throw std::invalid_argument("option " + a + " needs a value (see --help)");
      ++i;
      return next;
    };
    // Attached forms as in getopt: -t4, -p80, -i1000, -h500, -a2.
    std::string opt = a;
    std::string attached;
    if (a.size() > 2 && a[0] == '-' && a[1] != '-') {
      opt = a.substr(0, 2);
      attached = a.substr(2);
    }
    auto value_or_attached = [&]() -> std::string { return attached.empty() ? value() : attached; };

    if (opt == "--help" || opt == "-?") {
      o.help = true;
    } else if (opt == "-t" || opt == "--threads") {
      if (!attached.empty()) {
        o.threads = static_cast<int>(integer("-t", attached, 1, 1024));
      } else if (is_number(next)) {
        o.threads = static_cast<int>(integer("-t", value(), 1, 1024));
      } else {
        threads_per_cpu = true;
      }
    } else if (opt == "-p" || opt == "--priority") {
      o.priority = static_cast<int>(integer("-p", value_or_attached(), 0, 99));
    } else if (opt == "-i" || opt == "--interval") {
      o.interval_us = integer("-i", value_or_attached(), 100, 10'000'000);
    } else if (opt == "-d" || opt == "--distance") {
      o.distance_us = integer("-d", value_or_attached(), 0, 10'000'000);
    } else if (opt == "-l" || opt == "--loops") {
      o.loops = static_cast<std::uint64_t>(integer("-l", value_or_attached(), 0, 1'000'000'000'000LL));
    } else if (opt == "-D" || opt == "--duration") {
      o.duration_s = parse_duration_s(value_or_attached());
    } else if (opt == "-h" || opt == "--histogram") {
      o.histogram_us = static_cast<int>(integer("-h", value_or_attached(), 1, 1'000'000));
    } else if (opt == "-a" || opt == "--affinity") {
      if (!attached.empty()) {
        o.cpus = cpu_list(attached);
      } else if (next != nullptr && std::isdigit(static_cast<unsigned char>(next[0]))) {
        o.cpus = cpu_list(value());
      } else {
        o.affinity_all = true;
      }
    } else if (opt == "-m" || opt == "--mlockall") {
      o.mlockall = true;
    } else if (opt == "-q" || opt == "--quiet") {
      o.quiet = true;
    } else if (opt == "--default-system") {
      o.default_system = true;
    } else if (opt == "--strict") {
      o.strict = true;
    } else if (opt == "--json") {
      o.json_path = value();
    } else if (opt == "--histfile") {
      o.histfile = value();
    } else if (opt.rfind("--histfile=", 0) == 0) {
      o.histfile = opt.substr(11);
    } else if (opt.rfind("--json=", 0) == 0) {
      o.json_path = opt.substr(7);
    } else if (opt == "--load") {
      o.load = true;
    } else if (opt == "--load-only") {
      o.load_only_s = parse_duration_s(value());
    } else if (opt == "--load-fpu") {
      o.load_fpu = static_cast<int>(integer("--load-fpu", value(), 0, 64));
    } else if (opt == "--with-filter") {
      o.with_filter = true;
    } else if (opt == "--filter-priority") {
      o.filter_priority = static_cast<int>(integer("--filter-priority", value(), 0, 99));
    } else if (opt == "--filter-rate") {
      o.filter_rate_hz = static_cast<double>(integer("--filter-rate", value(), 0, 1000));
    } else if (opt == "--plot") {
      o.plot_path = value();
    } else if (opt == "--plot-input") {
      const std::string v = value();
      const std::size_t colon = v.find(':');
      o.plot_inputs.push_back({v.substr(0, colon), colon == std::string::npos ? "" : v.substr(colon + 1)});
    } else {
      throw std::invalid_argument("unknown option '" + a + "' (see navbox-latency --help)");
    }
  }
  if (!o.histfile.empty() && o.histogram_us == 0) {
    throw std::invalid_argument("--histfile needs -h US (the histogram's range)");
  }
  if (threads_per_cpu) o.threads = -1;  // resolved against the online CPUs by the caller
  if (!o.plot_path.empty() && o.plot_inputs.empty()) {
    throw std::invalid_argument("--plot needs at least one --plot-input FILE[:LABEL] (a -h histogram file)");
  }
  return o;
}

const char* latency_usage() {
  return R"(navbox-latency: wake-up latency of periodic RT threads built from navbox's own
executive (PosixRtThread + PeriodicTimer + DeadlineMonitor over the Linux clock),
with cyclictest's options and output formats so that the two compare line by line.

usage: navbox-latency [options]
  -t [NUM]          threads (without NUM: one per online CPU; default 1)
  -p PRIO           SCHED_FIFO priority of the threads (1..99; 0: SCHED_OTHER)
  -i US             interval of thread 0 in microseconds (default 1000)
  -d US             interval distance between threads without -h (default 500)
  -l LOOPS          cycles per thread (default: endless)
  -D TIME           run time: seconds, or with m/h/d suffix (30, 5m, 1h)
  -h US             print a latency histogram up to US microseconds after the run
  -a [CPUSET]       pin thread N to CPU N, or to CPUSET round robin (2, 0,3, 3-5,0)
  -m                mlockall(MCL_CURRENT|MCL_FUTURE)
  -q                print only the summary at the end
  --json FILE       write the results as JSON (cyclictest's layout plus navbox's
                    DeadlineMonitor figures)
  --histfile FILE   write the -h histogram to FILE instead of stdout
  --default-system  do not set /dev/cpu_dma_latency to 0 (cyclictest's option)
  --strict          fail if SCHED_FIFO, affinity or mlockall is refused
                    (default: run anyway and say what was refused)
  --load            generate the thesis load (Paper 3 sec. 3.2: file-system
                    traversal, whetstone FPU, 819 Hz device polling) in child
                    processes while measuring
  --load-fpu N      whetstone processes of the load (default 1)
  --load-only TIME  generate that load for TIME and exit (to load another tool)
  --with-filter     also run an LR-INS filter (LrIns<double>, clone slots nearly
                    full) in its own thread while the threads measure
  --filter-rate HZ  0 (default): the filter runs flat out, a whole CPU, as
                    SCHED_OTHER; HZ > 0: in real time, one cycle per 1/HZ s
                    (navbox-rt: 100), as SCHED_FIFO one below -p
  --filter-priority P  override the filter thread's priority (0: SCHED_OTHER;
                    a flat-out SCHED_FIFO thread is throttled by the kernel's
                    sched_rt_runtime_us and starves its CPU: avoid)
  --plot PNG --plot-input FILE[:LABEL] [--plot-input ...]
                    draw the histograms of -h output files (navbox-latency's or
                    cyclictest's) as a PNG like the thesis' Fig. 6, and exit
  --help            this text

example (the thesis' invocation): navbox-latency -t 4 -p 75 -h 500 -i 1000 -D 1h --load -m
)";
}

}  // namespace navbox::latency
