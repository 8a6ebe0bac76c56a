// navbox-latency's cyclictest-format output (see latency_report.hpp).
#include "latency_report.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <fstream>

namespace navbox::latency {

std::string summary_line(int index, int tid, int priority, std::int64_t interval_us, const CyclicSummary& s) {
  char line[200];
  // cyclictest 2.x: "T:%2d (%5d) P:%2d I:%ld C:%7lu Min:%7ld Act:%5ld Avg:%5ld Max:%8ld"
  std::snprintf(line, sizeof line, "T:%2d (%5d) P:%2d I:%ld C:%7lu Min:%7ld Act:%5ld Avg:%5ld Max:%8ld", index, tid,
                priority, static_cast<long>(interval_us), static_cast<unsigned long>(s.cycles),
                static_cast<long>(s.min_us), static_cast<long>(s.act_us), static_cast<long>(s.avg_us()),
                static_cast<long>(s.max_us));
  return line;
}

void write_histogram(std::FILE* out, const std::vector<ThreadResult>& threads) {
  if (threads.empty()) return;
  const std::size_t bins = threads.front().measurement->histogram().size();
  std::vector<unsigned long long> totals(threads.size(), 0);
  std::fprintf(out, "# Histogram\n");
  for (std::size_t i = 0; i < bins; ++i) {
    std::fprintf(out, "%06zu ", i);
    for (std::size_t j = 0; j < threads.size(); ++j) {
      const std::uint64_t c = threads[j].measurement->histogram()[i];
      std::fprintf(out, "%06" PRIu64, c);
      if (j + 1 < threads.size()) std::fprintf(out, "\t");
      totals[j] += c;
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "# Total:");
  for (auto t : totals) std::fprintf(out, " %09llu", t);
  std::fprintf(out, "\n# Min Latencies:");
  for (const auto& t : threads) std::fprintf(out, " %05ld", static_cast<long>(t.measurement->summary().min_us));
  std::fprintf(out, "\n# Avg Latencies:");
  for (const auto& t : threads) std::fprintf(out, " %05ld", static_cast<long>(t.measurement->summary().avg_us()));
  std::fprintf(out, "\n# Max Latencies:");
  for (const auto& t : threads) std::fprintf(out, " %05ld", static_cast<long>(t.measurement->summary().max_us));
  std::fprintf(out, "\n# Histogram Overflows:");
  for (const auto& t : threads) std::fprintf(out, " %05" PRIu64, t.measurement->histogram_overflows());
  std::fprintf(out, "\n# Histogram Overflow at cycle number:\n");
  for (std::size_t j = 0; j < threads.size(); ++j) {
    const CyclicMeasurement& m = *threads[j].measurement;
    std::fprintf(out, "# Thread %zu:", j);
    for (std::size_t k = 0; k < m.overflow_cycles_recorded(); ++k) {
      std::fprintf(out, " %05" PRIu64, m.overflow_cycles()[k]);
    }
    if (m.overflow_cycles_recorded() < m.histogram_overflows()) {
      std::fprintf(out, " # %05" PRIu64 " others", m.histogram_overflows() - m.overflow_cycles_recorded());
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "\n");
}

void write_deadline_lines(std::FILE* out, const std::vector<ThreadResult>& threads) {
  for (std::size_t j = 0; j < threads.size(); ++j) {
    const auto& d = threads[j].measurement->monitor().local();
    const auto& w = d.wakeup_latency;
    std::fprintf(out,
                 "# navbox T:%2zu wakeups %" PRIu64 " p50 %.1f us p99 %.1f us max %.1f us late(>%ld us) %" PRIu64
                 " overruns %" PRIu64 " skipped %" PRIu64 "\n",
                 j, d.wakeups, static_cast<double>(w.p50_ns()) * 1e-3, static_cast<double>(w.p99_ns()) * 1e-3,
                 static_cast<double>(w.max_ns) * 1e-3,
                 static_cast<long>(threads[j].measurement->config().interval_ns / 10'000), d.late_wakeups, d.overruns,
                 d.skipped_periods);
  }
}

namespace {

/// `v` rounded to `decimals` places, as cyclictest prints its averages.
double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

nlohmann::ordered_json thread_json(const ThreadResult& t) {
  const CyclicMeasurement& m = *t.measurement;
  const CyclicSummary s = m.summary();
  const auto& d = m.monitor().local();
  nlohmann::ordered_json histogram = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < m.histogram().size(); ++i) {
    if (m.histogram()[i] != 0) histogram[std::to_string(i)] = m.histogram()[i];
  }
  const double avg = s.cycles ? static_cast<double>(s.sum_us) / static_cast<double>(s.cycles) : 0.0;
  return {{"histogram", histogram},
          {"cycles", s.cycles},
          {"min", s.cycles ? s.min_us : 0},
          {"max", s.max_us},
          {"avg", rounded(avg, 2)},
          {"cpu", t.cpu},
          {"priority", t.priority},
          {"fifo", t.fifo_granted},
          {"interval_us", m.config().interval_ns / 1000},
          {"deadline",
           {{"wakeups", d.wakeups},
            {"late_wakeups", d.late_wakeups},
            {"late_threshold_ns", m.config().interval_ns / 10},
            {"overruns", d.overruns},
            {"skipped_periods", d.skipped_periods},
            {"early_wakeups", d.early_wakeups},
            {"min_ns", d.wakeup_latency.count ? d.wakeup_latency.min_ns : 0},
            {"mean_ns", d.wakeup_latency.mean_ns()},
            {"p50_ns", d.wakeup_latency.p50_ns()},
            {"p99_ns", d.wakeup_latency.p99_ns()},
            {"max_ns", d.wakeup_latency.max_ns},
            {"max_lateness_ns", d.max_lateness_ns}}}};
}

}  // namespace

nlohmann::ordered_json json_report(const LatencyOptions& options, const std::vector<ThreadResult>& threads,
                                   const JsonExtras& extras) {
  utsname u{};
  ::uname(&u);
  int realtime = 0;  // as cyclictest: 1 on a PREEMPT_RT kernel
  if (std::FILE* rt = std::fopen("/sys/kernel/realtime", "r")) {
    if (std::fscanf(rt, "%d", &realtime) != 1) realtime = 0;
    std::fclose(rt);
  }
  nlohmann::ordered_json report = {
      {"file_version", 1},
      {"tool", "navbox-latency"},
      {"cmdline:", options.command_line},  // sic: cyclictest's key
      {"start_time", extras.start_time},
      {"end_time", extras.end_time},
      {"sysinfo",
       {{"sysname", u.sysname}, {"release", u.release}, {"version", u.version}, {"machine", u.machine},
        {"realtime", realtime}}},
      {"memory_locked", extras.memory_locked},
      {"load", options.load},
      {"num_threads", threads.size()}};
  nlohmann::ordered_json thread = nlohmann::ordered_json::object();
  for (std::size_t j = 0; j < threads.size(); ++j) thread[std::to_string(j)] = thread_json(threads[j]);
  report["thread"] = thread;
  if (!extras.filter_summary.is_null()) report["filter"] = extras.filter_summary;
  return report;
}

bool write_json(const std::string& path, const LatencyOptions& options, const std::vector<ThreadResult>& threads,
                const JsonExtras& extras) {
  std::ofstream f(path);
  if (!f) return false;
  f << json_report(options, threads, extras).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
    << '\n';
  return static_cast<bool>(f);
}

}  // namespace navbox::latency
