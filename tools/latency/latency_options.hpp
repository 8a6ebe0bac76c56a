// Command line of navbox-latency: the options of rt-tests' cyclictest that it
// mirrors (-t -p -i -d -l -D -h -a -m -q, --json, --default-system) and its
// own (--load, --load-only, --with-filter, --plot, --strict), parsed by
// CLI11. Parsing throws std::invalid_argument with CLI11's message and what to
// run for help.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace navbox::latency {

struct PlotInput {
  std::string path;   ///< a file in cyclictest's -h format ("# Histogram" ...)
  std::string label;  ///< panel title; the file name when empty
};

struct LatencyOptions {
  int threads = 1;
  int priority = 0;                 ///< SCHED_FIFO priority; 0: SCHED_OTHER (as cyclictest without -p)
  std::int64_t interval_us = 1000;
  std::int64_t distance_us = 500;   ///< added per thread when no histogram is asked for
  std::uint64_t loops = 0;          ///< 0: until -D or a signal
  double duration_s = 0;            ///< 0: no limit
  int histogram_us = 0;             ///< 0: no histogram
  std::vector<int> cpus;            ///< -a: round robin over these; empty: no affinity
  bool affinity_all = false;        ///< -a without a list: thread i on CPU i
  bool mlockall = false;
  bool quiet = false;
  bool default_system = false;      ///< do not write /dev/cpu_dma_latency
  bool strict = false;              ///< refuse to run without SCHED_FIFO / affinity / mlockall
  std::string json_path;
  std::string histfile;             ///< --histfile: the -h block goes there instead of stdout
  bool load = false;                ///< run the thesis load while measuring
  double load_only_s = -1;          ///< --load-only S: only generate the load for S seconds (≥ 0)
  int load_fpu = 1;                 ///< whetstone processes of the load
  bool with_filter = false;         ///< an LR-INS filter at full capacity in another thread
  int filter_priority = -1;         ///< its SCHED_FIFO priority; -1: 0 flat out, one below -p in real time
  double filter_rate_hz = 0;        ///< 0: flat out; else real time at this cycle rate
  std::string plot_path;            ///< --plot PNG: render histograms and exit
  std::vector<PlotInput> plot_inputs;
  bool help = false;
  std::string command_line;
};

/// Parses argv; throws std::invalid_argument on any bad option.
LatencyOptions parse_latency_options(int argc, char** argv);
/// The --help text.
std::string latency_usage();
/// "30", "30s", "5m", "1h", "1d" -> seconds; throws std::invalid_argument.
double parse_duration_s(const std::string& text);

}  // namespace navbox::latency
