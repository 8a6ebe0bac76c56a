// Statistics, Cortex-A8 estimate, Markdown and JSON of navbox-wcet (see the header).
#include "tools/wcet/wcet_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace navbox::wcet {

namespace {

double nearest_rank(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto rank = std::size_t(std::ceil(q * double(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// v with `decimals` digits after the point.
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// ARMv7 instructions per x86-64 instruction and A8 cycles per instruction,
// low / mid / high (see a8_assumptions for why).
struct A8Factors {
  double isa[3];
  double cpi[3];
};
constexpr A8Factors kDouble{{1.5, 1.7, 2.0}, {3.0, 4.5, 6.0}};
constexpr A8Factors kFloatNeon{{1.0, 1.2, 1.5}, {1.5, 2.0, 2.5}};
constexpr double kA8ClockHz = 1e9;

}  // namespace

TimeSummary summarize(std::vector<double>& s) {
  std::sort(s.begin(), s.end());
  TimeSummary t;
  t.runs = int(s.size());
  if (s.empty()) return t;
  t.min_us = s.front();
  t.max_us = s.back();
  t.median_us = nearest_rank(s, 0.5);
  t.p99_us = nearest_rank(s, 0.99);
  return t;
}

A8Estimate a8_estimate(std::uint64_t i, bool float_scalar) {
  const A8Factors& f = float_scalar ? kFloatNeon : kDouble;
  auto t = [&](int k) { return double(i) * f.isa[k] * f.cpi[k] / kA8ClockHz * 1e6; };
  return {t(0), t(1), t(2)};
}

std::string a8_assumptions(bool float_scalar) {
  std::string s =
      "Cortex-A8 estimate (OMAP3730 @ 1 GHz): t = I_x86 * r * CPI / 1 GHz, from the x86-64 "
      "instruction count I_x86 "
      "of this build (-O3, baseline x86-64 = SSE2, which packs 2 doubles or 4 floats per "
      "instruction in the "
      "vectorized UD loops). ";
  if (!float_scalar) {
    s += "Double: r = 1.5 / 1.7 / 2.0 ARMv7 instructions per x86-64 instruction (low / mid / "
         "high): ARMv7 VFP has no "
         "double SIMD (NEON is single precision only, so Eigen does not vectorize double on ARMv7 "
         "and GCC cannot "
         "either), x86 loops packed 2-wide become two scalar VFP operations, and ARM's load/store "
         "ISA needs separate "
         "loads where x86 uses memory operands. CPI = 3 / 4.5 / 6: the A8's VFPLite unit is not "
         "pipelined; GCC's "
         "Cortex-A8 scheduling model (gcc/config/arm/cortex-a8-neon.md) reserves it for 9 cycles "
         "per VADD.F64, 16 "
         "per VMUL.F64 and 25 per VMLA.F64 (latencies 10 / 17 / 26). The UD inner loops issue "
         "about one "
         "double multiply-add per 5-6 instructions (two loads, the FP operation(s), loop "
         "overhead), so the FP unit "
         "bounds the CPI at about 25 / 5.5 = 4.5 while the integer side of the dual-issue in-order "
         "pipeline would "
         "manage about 1.5. The double penalty on the A8 is large: the same code in float needs "
         "roughly a quarter of "
         "the time (its dot-product reductions stay scalar), and about a tenth once those are "
         "vectorized on NEON.";
  } else {
    s += "Float: r = 1.0 / 1.2 / 1.5, CPI = 1.5 / 2.0 / 2.5, assuming the float build runs on NEON "
         "(-mfpu=neon and "
         "-ffast-math or -funsafe-math-optimizations, without which GCC does not vectorize float "
         "on ARMv7 because "
         "NEON flushes denormals), where multiply-accumulate is pipelined (one 4-lane VMLA.F32 "
         "issued every 2 "
         "cycles) and the dual-issue in-order pipeline sustains an IPC of about 0.5. Scalar float "
         "on VFPLite "
         "(no NEON) is not pipelined either (9 / 11 / 20 cycles for VADD / VMUL / VMLA.F32 per "
         "gcc/config/arm/cortex-a8-neon.md): then use the double figures.";
  }
  s += " Not modelled: the A8's 32 KiB L1 and 256 KiB L2 (the 99-state UD factor, the prediction "
       "description and their scratch, ~0.4 MB in double, "
       "do not fit L2), so cold cycles are slower still. Measure on the board before trusting "
       "these numbers.";
  return s;
}

double StepResult::worst_max_us() const {
  return std::max(warm ? warm->max_us : 0.0, cold ? cold->max_us : 0.0);
}
double StepResult::worst_p99_us() const {
  return std::max(warm ? warm->p99_us : 0.0, cold ? cold->p99_us : 0.0);
}
double StepResult::worst_median_us() const {
  return std::max(warm ? warm->median_us : 0.0, cold ? cold->median_us : 0.0);
}
double StepResult::best_min_us() const {
  if (warm && cold) return std::min(warm->min_us, cold->min_us);
  return warm ? warm->min_us : cold ? cold->min_us : 0.0;
}

const StepResult* Report::worst_cycle() const {
  const StepResult* worst = nullptr;
  const auto size = [&](const StepResult& s) {
    return timed ? s.worst_max_us() : double(s.instructions.value_or(0));
  };
  for (const auto& s : steps) {
    if (s.name.rfind("worst_cycle", 0) == 0 && (worst == nullptr || size(s) > size(*worst))) worst = &s;
  }
  return worst;
}

std::string markdown(const Report& r) {
  const bool is_float = r.scalar == "float";
  std::string m;
  m += "# navbox-wcet: LR-INS worst-case execution times (" + r.scalar + ", 99 states)\n\n";
  m += "- machine: " + r.cpu_model + ", pinned to CPU " + std::to_string(r.pinned_cpu) + ", " +
       r.scheduling + ", memory " + (r.memory_locked ? "locked" : "not locked") + "\n";
  m += "- build: " + r.build_type +
       "; IMU samples per filter cycle: " + std::to_string(r.imu_per_cycle) +
       "; runs per step and mode: " + std::to_string(r.runs) + "\n";
  m += "- last-level cache: " + std::to_string(r.llc_bytes >> 20) + " MiB (" + r.llc_source +
       "); cold runs write " + std::to_string(r.flush_bytes >> 20) + " MiB before each run\n";
  m += "- instruction counts: " + r.instructions_source + "\n";
  if (!r.instructions_hint.empty()) m += "- " + r.instructions_hint + "\n";
  m += "\n";
  if (r.timed) {
    m += "| step | warm median | warm p99 | warm max | cold median | cold p99 | cold max | min | "
         "instructions | "
         "A8 est. (low-mid-high) |\n";
    m += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  } else {
    m += "| step | instructions | A8 est. (low-mid-high) |\n|---|---:|---:|\n";
  }
  auto us = [](const std::optional<TimeSummary>& t, double TimeSummary::*f) {
    return t ? fixed((*t).*f, 1) : std::string("-");
  };
  for (const auto& s : r.steps) {
    std::string instr = s.instructions ? std::to_string(*s.instructions) : std::string("n/a");
    std::string a8 = "n/a";
    if (s.instructions) {
      const A8Estimate e = a8_estimate(*s.instructions, is_float);
      a8 = fixed(e.low_us, 0) + "-" + fixed(e.mid_us, 0) + "-" + fixed(e.high_us, 0) + " us";
    }
    if (r.timed) {
      m += "| " + s.name + " | " + us(s.warm, &TimeSummary::median_us) + " | " +
           us(s.warm, &TimeSummary::p99_us) + " | " + us(s.warm, &TimeSummary::max_us) + " | " +
           us(s.cold, &TimeSummary::median_us) + " | " + us(s.cold, &TimeSummary::p99_us) + " | " +
           us(s.cold, &TimeSummary::max_us) + " | " + fixed(s.best_min_us(), 1) + " | " + instr +
           " | " + a8 + " |\n";
    } else {
      m += "| " + s.name + " | " + instr + " | " + a8 + " |\n";
    }
  }
  if (r.timed && std::any_of(r.steps.begin(), r.steps.end(),
                             [](const StepResult& s) { return s.cold_code_warm && s.warm && s.cold; })) {
    m += "\nCold penalty split (`--cold-split`): medians in us; *code warm* = after the flush the "
         "step ran once, untimed, on a copy of its state, so its code and inputs are in the caches "
         "and its state is not.\n\n"
         "| step | warm | cold | cold, code warm | share of the cold penalty that is code |\n"
         "|---|---:|---:|---:|---:|\n";
    for (const auto& s : r.steps) {
      if (!s.cold_code_warm || !s.warm || !s.cold) continue;
      const double penalty = s.cold->median_us - s.warm->median_us;
      const double code = s.cold->median_us - s.cold_code_warm->median_us;
      m += "| " + s.name + " | " + fixed(s.warm->median_us, 1) + " | " + fixed(s.cold->median_us, 1) +
           " | " + fixed(s.cold_code_warm->median_us, 1) + " | " +
           (penalty > 0.0 ? fixed(100.0 * code / penalty, 0) + " %" : std::string("-")) + " |\n";
    }
  }
  m += "\nTimes in microseconds. Steps:\n\n";
  for (const auto& s : r.steps) m += "- `" + s.name + "`: " + s.what + "\n";
  if (r.timed) {
    if (const StepResult* w = r.worst_cycle()) {
      const double wc = w->worst_max_us();
      m += "\n**Worst cycle (" + w->name + "): " + fixed(wc, 1) + " us = " + fixed(100.0 * wc / r.period_us, 1) +
           " % of the " + fixed(r.period_us, 0) +
           " us period** (target <= " + fixed(r.target_us, 0) +
           " us: " + (wc <= r.target_us ? "met" : "NOT met") + ").\n";
    }
  }
  m += "\n" + a8_assumptions(is_float) + "\n";
  return m;
}

std::string json(const Report& r) {
  nlohmann::ordered_json report = {{"tool", "navbox-wcet"},
                                   {"scalar", r.scalar},
                                   {"states", 99},
                                   {"period_us", r.period_us},
                                   {"target_us", r.target_us},
                                   {"imu_per_cycle", r.imu_per_cycle},
                                   {"runs", r.runs},
                                   {"timed", r.timed}};
  report["machine"] = {{"cpu_model", r.cpu_model},
                       {"pinned_cpu", r.pinned_cpu},
                       {"scheduling", r.scheduling},
                       {"memory_locked", r.memory_locked},
                       {"llc_bytes", r.llc_bytes},
                       {"llc_source", r.llc_source},
                       {"flush_bytes", r.flush_bytes},
                       {"build_type", r.build_type}};
  report["instructions_source"] = r.instructions_source;
  nlohmann::ordered_json steps = nlohmann::ordered_json::object();
  for (const auto& s : r.steps) {
    nlohmann::ordered_json step = {{"what", s.what}};
    if (r.timed) {
      step["min_us"] = s.best_min_us();
      step["median_us"] = s.worst_median_us();
      step["p99_us"] = s.worst_p99_us();
      step["max_us"] = s.worst_max_us();
      for (const auto* mode : {"warm", "cold", "cold_code_warm"}) {
        const std::string name = mode;
        const auto& t = name == "warm" ? s.warm : name == "cold" ? s.cold : s.cold_code_warm;
        if (!t) continue;
        step[name] = {{"runs", t->runs},
                      {"min_us", t->min_us},
                      {"median_us", t->median_us},
                      {"p99_us", t->p99_us},
                      {"max_us", t->max_us}};
      }
    }
    if (s.instructions) {
      step["instructions"] = *s.instructions;
      const A8Estimate e = a8_estimate(*s.instructions, r.scalar == "float");
      step["a8_estimate_us"] = {{"low", e.low_us}, {"mid", e.mid_us}, {"high", e.high_us}};
    } else {
      step["instructions"] = nullptr;
    }
    step["allocations"] = s.allocations;
    steps[s.name] = step;
  }
  report["steps"] = steps;
  if (r.timed) {
    const StepResult* w = r.worst_cycle();
    const double wc = w != nullptr ? w->worst_max_us() : std::nan("");
    report["worst_cycle_step"] = w != nullptr ? w->name : std::string();
    report["worst_cycle_us"] = wc;  // null when there is no worst cycle
    report["worst_cycle_fraction_of_period"] = wc / r.period_us;
    report["target_met"] = w != nullptr && wc <= r.target_us;
  }
  report["a8_assumptions"] = a8_assumptions(r.scalar == "float");
  return report.dump(2);
}

}  // namespace navbox::wcet
