// navbox-latency: a cyclictest-compatible measurement of the wake-up latency
// of periodic RT threads built from navbox's own executive (PosixRtThread,
// PeriodicTimer, DeadlineMonitor, LinuxClock), optionally under the thesis
// load (--load) and beside an LR-INS filter at full capacity (--with-filter).
// `navbox-latency --help` lists the options.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cyclic_measurement.hpp"
#include "filter_load.hpp"
#include "hal/linux/posix_rt_thread.hpp"
#include "histogram_plot.hpp"
#include "sim/plots/plot_script.hpp"
#include "latency_options.hpp"
#include "latency_report.hpp"
#include "load_generator.hpp"

namespace {

using namespace navbox;
using namespace navbox::latency;

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_signal(int) { g_stop.store(true); }

std::string now_text() {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%a, %d %b %Y %H:%M:%S +0000", &tm);
  return buf;
}

/// cyclictest keeps /dev/cpu_dma_latency open at 0 µs (no deep C-states) for
/// the run; so does navbox-latency, unless --default-system.
class DmaLatencyTarget {
 public:
  void set_zero() {
    fd_ = ::open("/dev/cpu_dma_latency", O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
      std::fprintf(stderr, "navbox-latency: cannot open /dev/cpu_dma_latency (%s): C-states stay as they are\n",
                   std::strerror(errno));
      return;
    }
    const std::int32_t zero = 0;
    if (::write(fd_, &zero, sizeof zero) == static_cast<ssize_t>(sizeof zero)) {
      std::printf("# /dev/cpu_dma_latency set to 0us\n");
    }
  }
  ~DmaLatencyTarget() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_ = -1;
};

int plot_only(const LatencyOptions& o) {
  if (!plot_histograms(o.plot_inputs, o.plot_path)) return navbox::plots::kPlotFailedStatus;
  std::printf("navbox-latency: wrote %s (%zu histogram(s))\n", o.plot_path.c_str(), o.plot_inputs.size());
  return 0;
}

void sleep_until_stop_or(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!g_stop.load() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

int load_only(const LatencyOptions& o) {
  LoadGenerator load;
  std::string error;
  if (!load.start({.fpu_processes = o.load_fpu}, error)) {
    std::fprintf(stderr, "navbox-latency: %s\n", error.c_str());
    return 1;
  }
  std::printf("navbox-latency: load running (%s) for %.0f s\n", load.describe().c_str(), o.load_only_s);
  std::fflush(stdout);
  sleep_until_stop_or(o.load_only_s);
  load.stop();
  return 0;
}

int measure(LatencyOptions o) {
  const int cpus = hal::linux_port::online_cpu_count();
  if (o.threads < 0) o.threads = cpus;

  LoadGenerator load;  // forked before any thread exists
  if (o.load) {
    std::string error;
    if (!load.start({.fpu_processes = o.load_fpu}, error)) {
      std::fprintf(stderr, "navbox-latency: %s\n", error.c_str());
      return 1;
    }
    std::fprintf(stderr, "# load: %s\n", load.describe().c_str());
  }
  const hal::RtPolicy policy = o.strict ? hal::RtPolicy::kStrict : hal::RtPolicy::kBestEffort;

  DmaLatencyTarget dma;
  if (!o.default_system) dma.set_zero();

  hal::linux_port::MemoryLockReport lock_report;
  if (o.mlockall) {
    const hal::Status st = hal::linux_port::lock_process_memory(policy, lock_report);
    if (!st.ok()) {
      std::fprintf(stderr, "navbox-latency: mlockall refused (%s; %s): run as root or raise RLIMIT_MEMLOCK, or drop -m/--strict\n",
                   st.what, lock_report.message);
      return 1;
    }
    if (!lock_report.locked) std::fprintf(stderr, "navbox-latency: warning: %s\n", lock_report.message);
  }

  std::unique_ptr<FilterLoad> filter;
  hal::linux_port::PosixRtThread filter_thread;
  if (o.with_filter) {
    std::string error;
    filter = FilterLoad::create(g_stop, o.filter_rate_hz, error);
    if (!filter) {
      std::fprintf(stderr, "navbox-latency: --with-filter: %s\n", error.c_str());
      return 1;
    }
  }

  std::vector<std::unique_ptr<CyclicMeasurement>> measurements;
  std::vector<ThreadResult> results;
  std::int64_t interval_us = o.interval_us;
  for (int i = 0; i < o.threads; ++i) {
    CyclicConfig c;
    c.index = i;
    c.interval_ns = interval_us * 1000;
    c.loops = o.loops;
    c.histogram_us = o.histogram_us;
    measurements.push_back(std::make_unique<CyclicMeasurement>(c, g_stop));
    if (o.histogram_us == 0) interval_us += o.distance_us;  // cyclictest: same interval with -h
    ThreadResult r;
    r.measurement = measurements.back().get();
    if (o.affinity_all) r.cpu = i % cpus;
    if (!o.cpus.empty()) r.cpu = o.cpus[static_cast<std::size_t>(i) % o.cpus.size()];
    results.push_back(r);
  }

  const std::string start_time = now_text();

  if (filter) {
    hal::RtThreadAttributes fa;
    fa.name = "navbox-filter";
    const int below = o.priority > 1 ? o.priority - 1 : 0;
    fa.priority = o.filter_priority >= 0 ? o.filter_priority : (o.filter_rate_hz > 0 ? below : 0);
    fa.cpu = -1;
    hal::linux_port::RtStartReport fr;
    const hal::Status st = filter_thread.start(fa, policy, FilterLoad::body, filter.get(), fr);
    if (!st.ok()) {
      std::fprintf(stderr, "navbox-latency: filter thread: %s (%s)\n", st.what, fr.message);
      return 1;
    }
    if (fr.message[0] != '\0') std::fprintf(stderr, "# filter thread: %s\n", fr.message);
  }

  std::vector<std::unique_ptr<hal::linux_port::PosixRtThread>> threads;
  std::vector<std::array<char, 16>> names(results.size());  // outlive the threads
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::snprintf(names[i].data(), names[i].size(), "navbox-lat%u", static_cast<unsigned>(i % 1000));
    hal::RtThreadAttributes a;
    a.name = names[i].data();
    a.priority = o.priority;
    a.cpu = results[i].cpu;
    hal::linux_port::RtStartReport report;
    threads.push_back(std::make_unique<hal::linux_port::PosixRtThread>());
    const hal::Status st = threads.back()->start(a, policy, CyclicMeasurement::body, measurements[i].get(), report);
    if (!st.ok()) {
      std::fprintf(stderr,
                   "navbox-latency: thread %zu not started: %s (%s, errno %d). SCHED_FIFO needs root or "
                   "CAP_SYS_NICE (or an rtprio limit); drop --strict to run without it\n",
                   i, st.what, report.message, st.sys_errno);
      g_stop.store(true);
      threads.pop_back();
      break;
    }
    results[i].fifo_granted = report.fifo_granted && o.priority > 0;
    results[i].priority = report.fifo_granted ? o.priority : 0;
    if (a.cpu >= 0 && !report.affinity_granted) results[i].cpu = -1;
    const bool downgraded = (o.priority > 0 && !report.fifo_granted) || (a.cpu >= 0 && !report.affinity_granted);
    if (report.message[0] != '\0' && (downgraded || !o.quiet)) {
      std::fprintf(stderr, "# thread %zu: %s%s\n", i, downgraded ? "DOWNGRADED: " : "", report.message);
    }
  }

  auto print_lines = [&](bool final_print) {
    for (std::size_t i = 0; i < threads.size(); ++i) {
      std::printf("%s\n", summary_line(static_cast<int>(i), measurements[i]->tid(), results[i].priority,
                                       measurements[i]->config().interval_ns / 1000, measurements[i]->summary())
                              .c_str());
    }
    if (!final_print) std::printf("\033[%zuA", threads.size());
    std::fflush(stdout);
  };

  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    bool all_done = true;
    for (std::size_t i = 0; i < threads.size(); ++i) all_done = all_done && measurements[i]->finished();
    if (all_done || g_stop.load()) break;
    if (o.duration_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= o.duration_s) {
      break;
    }
    if (!o.quiet) print_lines(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  g_stop.store(true);
  for (auto& t : threads) (void)t->join();
  if (filter) (void)filter_thread.join();
  load.stop();
  const std::string end_time = now_text();
  results.resize(threads.size());

  int rc = 0;
  for (std::size_t i = 0; i < threads.size(); ++i) {
    if (measurements[i]->failure() != nullptr) {
      std::fprintf(stderr, "navbox-latency: thread %zu stopped early: %s\n", i, measurements[i]->failure());
      rc = 1;
    }
  }
  if (!o.quiet || o.histogram_us == 0) print_lines(true);  // cyclictest: -q with -h prints only the histogram
  if (o.histogram_us > 0) {
    std::FILE* hf = stdout;
    if (!o.histfile.empty()) {
      hf = std::fopen(o.histfile.c_str(), "w");
      if (hf == nullptr) {
        std::fprintf(stderr, "navbox-latency: cannot write --histfile %s: %s\n", o.histfile.c_str(), std::strerror(errno));
        hf = stdout;
        rc = 1;
      }
    }
    write_histogram(hf, results);
    if (hf != stdout) std::fclose(hf);
  }
  write_deadline_lines(stdout, results);
  nlohmann::ordered_json filter_summary;
  if (filter) {
    std::printf("%s\n", filter->summary_line().c_str());
    filter_summary = filter->summary_json();
  }
  if (!o.json_path.empty()) {
    const JsonExtras extras{lock_report.locked, start_time, end_time, filter_summary};
    if (!write_json(o.json_path, o, results, extras)) {
      std::fprintf(stderr, "navbox-latency: cannot write --json %s: %s\n", o.json_path.c_str(), std::strerror(errno));
      rc = 1;
    }
  }
  if (threads.size() != static_cast<std::size_t>(o.threads)) rc = 1;
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  LatencyOptions options;
  try {
    options = parse_latency_options(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "navbox-latency: %s\n", e.what());
    return 2;
  }
  ::signal(SIGINT, on_signal);
  ::signal(SIGTERM, on_signal);
  if (options.help) {
    std::fputs(latency_usage().c_str(), stdout);
    return 0;
  }
  try {
    if (!options.plot_path.empty()) return plot_only(options);
    if (options.load_only_s >= 0) return load_only(options);
    return measure(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "navbox-latency: %s\n", e.what());
    return 1;
  }
}
