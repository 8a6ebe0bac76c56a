// navbox-latency's output in rt-tests' cyclictest formats: the per-thread
// summary line ("T: 0 ( 1234) P:80 I:1000 C:  10000 Min: ..."), the -h
// histogram block ("# Histogram" ... "# Histogram Overflow at cycle number:")
// and a JSON file with cyclictest's layout plus the DeadlineMonitor figures.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cyclic_measurement.hpp"
#include "latency_options.hpp"

namespace navbox::latency {

struct ThreadResult {
  const CyclicMeasurement* measurement = nullptr;
  int priority = 0;            ///< the priority it actually runs at (0 when SCHED_FIFO was refused)
  int cpu = -1;                ///< pinned CPU, -1 none
  bool fifo_granted = false;
};

/// cyclictest's summary line (no newline).
std::string summary_line(int index, int tid, int priority, std::int64_t interval_us, const CyclicSummary& s);

/// cyclictest's -h block, written after the run.
void write_histogram(std::FILE* out, const std::vector<ThreadResult>& threads);

/// Extra lines navbox prints after the summary: the DeadlineMonitor's view
/// (p50/p99 from the log histogram, late wake-ups, overruns, skipped periods).
void write_deadline_lines(std::FILE* out, const std::vector<ThreadResult>& threads);

struct JsonExtras {
  bool memory_locked = false;
  std::string start_time;
  std::string end_time;
  nlohmann::ordered_json filter_summary;  ///< null, or the --with-filter summary object
};

/// The JSON result document (cyclictest's layout plus the DeadlineMonitor figures).
nlohmann::ordered_json json_report(const LatencyOptions& options, const std::vector<ThreadResult>& threads,
                                   const JsonExtras& extras);

/// Writes json_report() to `path`; false (and errno) when it cannot be written.
bool write_json(const std::string& path, const LatencyOptions& options, const std::vector<ThreadResult>& threads,
                const JsonExtras& extras);

}  // namespace navbox::latency
