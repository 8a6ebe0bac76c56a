// navbox-wcet: worst-case execution times of the LR-INS RT steps at full
// capacity (99 states), warm and with the caches flushed, with instruction
// counts (perf counters, or callgrind where a virtual machine refuses them)
// and a Cortex-A8 estimate. Prints a Markdown table; --json / --markdown save it.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rt_core/executive/allocation_counter.hpp"
#include "tools/wcet/callgrind_probe.hpp"
#include "tools/wcet/measurement_env.hpp"
#include "tools/wcet/wcet_options.hpp"
#include "tools/wcet/wcet_report.hpp"
#include "tools/wcet/wcet_steps.hpp"

#ifndef NAVBOX_WCET_BUILD_TYPE
#define NAVBOX_WCET_BUILD_TYPE "unknown"
#endif

namespace {

using navbox::wcet::Config;
using navbox::wcet::Step;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      if (p != std::string::npos) return line.substr(p + 2);
    }
  }
  return "unknown CPU";
}

void run_step_fn(void* step) { static_cast<Step*>(step)->run(); }

/// Restores, runs (through navbox_wcet_measured) and verifies; throws if the
/// step did not do what it claims.
void checked_run(Step& s) {
  s.restore();
  navbox_wcet_measured(&run_step_fn, &s);
  const std::string why = s.verify();
  if (!why.empty()) throw std::runtime_error("step " + s.name() + " did not do its work: " + why);
}

std::string counts_header(const Config& c) {
  return std::string("scalar ") + (c.is_float ? "float" : "double") + " imu_per_cycle " +
         std::to_string(c.imu_per_cycle);
}

std::map<std::string, std::uint64_t> read_counts(const Config& c) {
  std::ifstream in(c.instructions_from);
  if (!in)
    throw std::runtime_error("cannot read --instructions-from '" + c.instructions_from + "'");
  std::string line;
  std::map<std::string, std::uint64_t> out;
  bool header_ok = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("scalar ", 0) == 0) {
      if (line != counts_header(c)) {
        throw std::runtime_error("'" + c.instructions_from + "' holds counts for '" + line +
                                 "', this run is '" + counts_header(c) +
                                 "': rerun --callgrind with the same --float/--imu-per-cycle");
      }
      header_ok = true;
      continue;
    }
    std::istringstream s(line);
    std::string tag, name;
    std::uint64_t v = 0;
    if (s >> tag >> name >> v && tag == "step") out[name] = v;
  }
  if (!header_ok)
    throw std::runtime_error("'" + c.instructions_from + "' is not a navbox-wcet counts file");
  return out;
}

std::string own_args(const Config& c) {
  std::string a = c.is_float ? "--float" : "--double";
  a += " --imu-per-cycle " + std::to_string(c.imu_per_cycle);
  return a;
}

template <typename S>
int run(const Config& c) {
  using navbox::wcet::StepResult;
  navbox::wcet::Report report;
  report.scalar = c.is_float ? "float" : "double";
  report.imu_per_cycle = c.imu_per_cycle;
  report.runs = c.runs;
  report.cpu_model = cpu_model();
  report.build_type = NAVBOX_WCET_BUILD_TYPE;

  if (c.callgrind && !navbox::wcet::callgrind_compiled()) {
    throw std::runtime_error(
        "this navbox-wcet was built without valgrind/callgrind.h: apt-get install valgrind, "
        "reconfigure and rebuild");
  }
  if (c.callgrind && !navbox::wcet::running_on_valgrind()) {
    throw std::runtime_error(
        "--callgrind must run under valgrind:\n  " +
        navbox::wcet::callgrind_command(c.exe, c.callgrind_out,
                                        own_args(c) + " --counts-out " + c.counts_out));
  }
  std::fprintf(stderr, "[wcet] building the full-capacity filter states (%s)...\n",
               report.scalar.c_str());
  const navbox::wcet::WcetRig<S> rig(c.imu_per_cycle);
  auto steps = navbox::wcet::make_steps(rig);

  if (c.callgrind) {
    report.timed = false;
    report.runs = 1;
    report.instructions_source = "callgrind (Ir of navbox_wcet_measured, user space)";
    navbox::wcet::CallgrindSession session(c.callgrind_out);
    std::ofstream counts(c.counts_out);
    if (!counts) throw std::runtime_error("cannot write --counts-out '" + c.counts_out + "'");
    counts << "# navbox-wcet instruction counts (callgrind Ir, user space, one run per step)\n"
           << counts_header(c) << "\n";
    for (auto& s : steps) {
      std::fprintf(stderr, "[wcet] callgrind: %s\n", s->name().c_str());
      checked_run(*s);  // translate the code once outside the counted run
      s->restore();
      std::string error;
      const auto n = session.measure(&run_step_fn, s.get(), s->name(), error);
      if (!n) throw std::runtime_error(error);
      const std::string why = s->verify();
      if (!why.empty())
        throw std::runtime_error("step " + s->name() + " did not do its work: " + why);
      StepResult r;
      r.name = s->name();
      r.what = s->what();
      r.instructions = *n;
      report.steps.push_back(r);
      counts << "step " << s->name() << " " << *n << "\n";
    }
    std::fprintf(stderr, "[wcet] counts written to %s\n", c.counts_out.c_str());
  } else {
    const navbox::wcet::SchedulingReport sched =
        navbox::wcet::prepare_scheduling(c.cpu, c.fifo_priority, c.fifo);
    report.pinned_cpu = sched.cpu;
    report.memory_locked = sched.memory_locked;
    report.scheduling =
        sched.fifo
            ? "SCHED_FIFO " + std::to_string(sched.fifo_priority) + " (timed sections only)"
            : std::string("SCHED_OTHER") + (c.fifo ? " (SCHED_FIFO refused)" : " (--no-fifo)");
    if (!sched.notes.empty()) std::fprintf(stderr, "[wcet] note: %s\n", sched.notes.c_str());
    const navbox::wcet::LlcInfo llc = navbox::wcet::detect_llc();
    report.llc_bytes = c.llc_bytes > 0 ? c.llc_bytes : llc.bytes;
    report.llc_source = c.llc_bytes > 0 ? std::string("--llc-bytes") : llc.source;
    std::unique_ptr<navbox::wcet::CacheFlusher> flusher;
    if (c.cold) {
      flusher = std::make_unique<navbox::wcet::CacheFlusher>(2 * report.llc_bytes);
      report.flush_bytes = flusher->bytes();
    }
    navbox::wcet::InstructionCounter perf;
    std::map<std::string, std::uint64_t> counted;
    if (!c.instructions_from.empty()) {
      counted = read_counts(c);
      report.instructions_source = "callgrind, from " + c.instructions_from;
    } else if (perf.available()) {
      report.instructions_source =
          "perf_event_open PERF_COUNT_HW_INSTRUCTIONS (user space), max over the runs";
    } else {
      report.instructions_source =
          "perf counters unavailable here (" + perf.why_unavailable() + ")";
      report.instructions_hint =
          "perf counters unavailable here: run `" +
          navbox::wcet::callgrind_command(c.exe, c.callgrind_out,
                                          own_args(c) + " --counts-out " + c.counts_out) +
          "` and then this program with `--instructions-from " + c.counts_out + "`";
      std::fprintf(stderr, "[wcet] %s\n", report.instructions_hint.c_str());
    }
    int index = 0;
    for (auto& s : steps) {
      ++index;
      StepResult r;
      r.name = s->name();
      r.what = s->what();
      std::uint64_t max_instructions = 0;
      enum class Mode { kWarm, kCold, kColdCodeWarm };
      for (const Mode mode : {Mode::kWarm, Mode::kCold, Mode::kColdCodeWarm}) {
        const bool cold = mode != Mode::kWarm;
        if ((cold && !c.cold) || (!cold && !c.warm) || (mode == Mode::kColdCodeWarm && !c.cold_split)) continue;
        const char* mode_name = mode == Mode::kWarm ? "warm" : mode == Mode::kCold ? "cold" : "cold, code warm";
        std::vector<double> samples;
        samples.reserve(std::size_t(c.runs));
        checked_run(*s);  // warm-up: code, data and branch predictors
        for (int k = 0; k < c.runs; ++k) {
          if (k % 20 == 0) {
            std::fprintf(stderr, "\r[wcet] %d/%zu %-22s %s %d/%d   ", index, steps.size(),
                         s->name().c_str(), mode_name, k, c.runs);
          }
          s->restore();
          if (cold) flusher->flush();
          if (mode == Mode::kColdCodeWarm) s->run_on_a_copy();
          double us = 0.0;
          std::size_t allocations = 0;
          {
            const navbox::wcet::FifoSection fifo(sched);
            const navbox::executive::AllocationScope scope;
            perf.start();
            const auto t0 = std::chrono::steady_clock::now();
            navbox_wcet_measured(&run_step_fn, s.get());
            const auto t1 = std::chrono::steady_clock::now();
            const std::uint64_t n = perf.stop();
            allocations = scope.allocations();
            us = std::chrono::duration<double, std::micro>(t1 - t0).count();
            max_instructions = std::max(max_instructions, n);
          }
          r.allocations += allocations;
          const std::string why = s->verify();
          if (!why.empty())
            throw std::runtime_error("step " + s->name() + " did not do its work: " + why);
          samples.push_back(us);
        }
        (mode == Mode::kWarm ? r.warm : mode == Mode::kCold ? r.cold : r.cold_code_warm) =
            navbox::wcet::summarize(samples);
      }
      if (!c.instructions_from.empty()) {
        const auto it = counted.find(s->name());
        if (it == counted.end())
          throw std::runtime_error("no count for step " + s->name() + " in " + c.instructions_from);
        r.instructions = it->second;
      } else if (perf.available()) {
        r.instructions = max_instructions;
      }
      report.steps.push_back(r);
    }
    std::fprintf(stderr, "\r[wcet] done%60s\n", "");
  }

  const std::string md = navbox::wcet::markdown(report);
  std::fputs(md.c_str(), stdout);
  if (!c.markdown_path.empty()) {
    std::ofstream out(c.markdown_path);
    if (!(out << md)) throw std::runtime_error("cannot write --markdown '" + c.markdown_path + "'");
  }
  if (!c.json_path.empty()) {
    std::ofstream out(c.json_path);
    if (!(out << navbox::wcet::json(report) << "\n"))
      throw std::runtime_error("cannot write --json '" + c.json_path + "'");
  }
  int status = 0;
  for (const auto& s : report.steps) {
    if (s.allocations != 0) {
      std::fprintf(stderr, "[wcet] FAIL: step %s allocated %zu times in its timed runs\n",
                   s.name.c_str(), s.allocations);
      status = 1;
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Config c;
  if (const int status = navbox::wcet::parse_command_line(argc, argv, c); status >= 0) return status;
  try {
    return c.is_float ? run<float>(c) : run<double>(c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nnavbox-wcet: %s\n", e.what());
    return 1;
  }
}
