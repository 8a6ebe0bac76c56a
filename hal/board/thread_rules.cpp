// Thread rules of a board (see board_rules.hpp): references between sections
// and threads, priorities and their order, CPUs, stacks and periods.
#include <algorithm>
#include <cmath>

#include "hal/board/board_rules.hpp"
#include "hal/board/did_you_mean.hpp"
#include "hal/board/rule_context.hpp"

namespace navbox::board {
namespace {

using rules::num;
using rules::Use;

class ThreadRules : public rules::RuleContext {
 public:
  using RuleContext::RuleContext;

  void references() {
    const std::vector<Use> all = uses();
    std::vector<std::string_view> missing;
    for (const Use& u : all) {
      if (!thread_of(u)) {
        add(where(u.section, "thread"),
            "thread '" + *u.thread + "' named in [" + std::string(u.section) +
                "] is not defined: add a [thread." + *u.thread + "] section");
        missing.push_back(*u.thread);
      }
      for (const Use& other : all) {
        if (&other < &u && *other.thread == *u.thread) {
          add(where(u.section, "thread"),
              "thread '" + *u.thread + "' serves both [" + std::string(other.section) + "] and [" +
                  std::string(u.section) + "]: each needs its own thread");
        }
      }
    }
    for (const ThreadConfig& t : c_.threads) {
      const bool used =
          std::any_of(all.begin(), all.end(), [&](const Use& u) { return *u.thread == t.name; });
      if (!used) {
        add(where(tsec(t)),
            "[thread." + t.name + "] is not used by any section" + did_you_mean(t.name, missing));
      }
      if (t.name.size() > 15) {  // TASK_COMM_LEN - 1: pthread_setname_np refuses longer names
        add(where(tsec(t)), "thread name '" + t.name +
                               "' is longer than the 15 characters Linux keeps for a thread");
      }
    }
  }

  void priorities() {
    const std::vector<Use> all = uses();
    for (const Use& u : all) {
      const ThreadConfig* t = thread_of(u);
      if (!t || !ok(tsec(*t), "priority")) continue;
      if (u.real_time && (t->priority < 1 || t->priority > 99)) {
        add(where(tsec(*t), "priority"), "priority " + std::to_string(t->priority) + " of [thread." +
                                            t->name +
                                            "] is out of range 1..99 (SCHED_FIFO); this thread " +
                                            std::string(u.function) + " and is real-time");
      } else if (!u.real_time && t->priority != 0) {
        add(where(tsec(*t), "priority"),
            "priority " + std::to_string(t->priority) + " of [thread." + t->name +
                "]: the thread that talks DDS is not real-time, its priority must be "
                "0 (SCHED_OTHER)");
      }
    }
    // imu > trigger > filter > control: the IMU must never wait for a trigger, ...
    const std::string_view order[] = {"imu", "trigger", "filter", "can"};
    const ThreadConfig* above = nullptr;
    for (const std::string_view section : order) {
      const auto it =
          std::find_if(all.begin(), all.end(), [&](const Use& u) { return u.section == section; });
      if (it == all.end()) continue;
      const ThreadConfig* t = thread_of(*it);
      if (!t || !ok(tsec(*t), "priority") || t->priority < 1 || t->priority > 99) continue;
      if (above && t->priority >= above->priority) {
        add(where(tsec(*t), "priority"),
            "priority " + std::to_string(t->priority) + " of [thread." + t->name +
                "] must be below the " + std::to_string(above->priority) + " of [thread." +
                above->name + "]: the order is imu > trigger > filter > control");
      }
      above = t;
    }
  }

  void cpu(int value, std::string_view section, bool any_allowed, std::string_view what) {
    if (value == -1 && !any_allowed) {
      add(where(section, "cpu"), "'cpu = \"any\"' in [" + std::string(section) +
                                    "]: " + std::string(what) + " must be pinned to one CPU");
    } else if (value >= c_.cpu_count && ok("board", "cpu_count")) {
      add(where(section, "cpu"),
          "cpu " + std::to_string(value) + " in [" + std::string(section) +
              "] does not exist on this board (cpu_count = " + std::to_string(c_.cpu_count) +
              ": CPUs 0.." + std::to_string(c_.cpu_count - 1) + ")");
    }
  }

  void cpus() {
    for (const ThreadConfig& t : c_.threads) {
      if (!ok(tsec(t), "cpu")) continue;
      const bool rt = ok(tsec(t), "priority") && t.priority > 0;
      cpu(t.cpu, tsec(t), !rt, "a real-time thread");
    }
    for (const DaemonConfig& d : c_.daemons) {
      if (ok("daemon." + d.name, "cpu")) cpu(d.cpu, "daemon." + d.name, true, "");
    }
    if (!ok("board", "cpu_count")) return;
    for (const int i : c_.isolated_cpus) {
      if (i >= c_.cpu_count) {
        add(where("board", "isolated_cpus"), "isolated cpu " + std::to_string(i) +
                                                " does not exist on this board "
                                                "(cpu_count = " +
                                                std::to_string(c_.cpu_count) + ")");
      }
    }
    if (static_cast<int>(c_.isolated_cpus.size()) >= c_.cpu_count && !c_.isolated_cpus.empty()) {
      add(where("board", "isolated_cpus"),
          "all CPUs are isolated: leave at least one for Linux and the daemons");
    }
  }

  void stacks() {
    if (!ok("board", "arch")) return;
    const std::size_t minimum = min_stack_bytes(c_.arch);
    for (const ThreadConfig& t : c_.threads) {
      if (!ok(tsec(t), "stack_bytes")) continue;
      const SourcePosition at = where(tsec(t), "stack_bytes");
      const std::string what =
          "stack_bytes " + std::to_string(t.stack_bytes) + " of [thread." + t.name + "]";
      if (t.stack_bytes < minimum) {
        add(at, what + " is below the minimum " + std::to_string(minimum) + " for " +
                    std::string(to_string(c_.arch)));
      } else if (t.stack_bytes > kMaxStackBytes) {
        add(at, what + " is above " + std::to_string(kMaxStackBytes) +
                    ": the stack is locked and prefaulted");
      } else if (t.stack_bytes % 4096 != 0) {
        add(at,
            what +
                " is not a multiple of the 4096-byte page (the stack is prefaulted page by page)");
      }
    }
  }

  void periods() {
    for (const ThreadConfig& t : c_.threads) {
      if (ok(tsec(t), "period_s") && !(t.period_s > 0.0)) {
        add(where(tsec(t), "period_s"),
            "period_s " + num(t.period_s) + " of [thread." + t.name + "] must be positive");
      }
    }
    const ThreadConfig* imu_thread = nullptr;
    for (const Use& u : uses()) {
      const ThreadConfig* t = thread_of(u);
      if (!t) continue;
      const bool has_period = c_.source.line(tsec(*t), "period_s") != c_.source.line(tsec(*t));
      if (u.section == "trigger") {
        if (has_period) {
          add(where(tsec(*t), "period_s"), "[thread." + t->name +
                                              "] captures camera triggers and is driven by GPIO "
                                              "edges: remove period_s");
        }
        continue;
      }
      if (u.section == "dds") continue;  // the link thread may poll, or not
      if (!has_period) {
        add(where(tsec(*t)), "missing key 'period_s' in [thread." + t->name + "]: the thread " +
                                std::string(u.function) + " periodically");
        continue;
      }
      if (u.section == "imu") imu_thread = t;
    }
    if (!imu_thread || !ok(tsec(*imu_thread), "period_s") || imu_thread->period_s <= 0.0) return;
    if (c_.imu && ok("imu", "sample_rate_hz") && c_.imu->sample_rate_hz > 0.0) {
      const double expected = 1.0 / c_.imu->sample_rate_hz;
      if (std::abs(imu_thread->period_s - expected) > 1e-9 * expected) {
        add(where(tsec(*imu_thread), "period_s"),
            "period_s " + num(imu_thread->period_s) + " of [thread." + imu_thread->name +
                "] does not match the IMU's sample_rate_hz " + num(c_.imu->sample_rate_hz) +
                " (expected " + num(expected) + " s: one sample per wake-up)");
      }
    }
    for (const Use& u : uses()) {
      const ThreadConfig* t = thread_of(u);
      if (!t || t == imu_thread || (u.section != "filter" && u.section != "can")) continue;
      if (ok(tsec(*t), "period_s") && t->period_s > 0.0 && t->period_s < imu_thread->period_s) {
        add(where(tsec(*t), "period_s"), "period_s " + num(t->period_s) + " of [thread." + t->name +
                                            "] is shorter than the IMU period " +
                                            num(imu_thread->period_s) +
                                            " s: it would run without new IMU data");
      }
    }
  }
};

}  // namespace

void check_thread_rules(const BoardConfig& config, const ParsedKeys& parsed, ErrorSink& errors) {
  ThreadRules r(config, parsed, errors);
  r.references();
  r.priorities();
  r.cpus();
  r.stacks();
  r.periods();
}

}  // namespace navbox::board
