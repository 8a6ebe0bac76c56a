#include "sim/world/camera_trigger.hpp"

#include <cmath>

#include "sim/world/zoh_propagation.hpp"

namespace navbox::sim {

CameraTrigger::CameraTrigger(const CameraTriggerOptions& options)
    : options_(options), history_(options.history_capacity), next_t_ns_(trigger_time_ns(1)) {}

std::int64_t CameraTrigger::trigger_time_ns(std::uint64_t seq) const {
  return options_.first_trigger_ns +
         std::llround(static_cast<double>(seq - 1) * (1e9 / options_.rate_hz));
}

std::optional<estimation::TriggerEvent> CameraTrigger::update(const TruthState& prev,
                                                              const TruthState& now) {
  if (next_t_ns_ > now.t_ns) return std::nullopt;
  estimation::TriggerEvent ev;
  ev.line = options_.line;
  ev.seq = next_seq_;
  ev.t_ns = next_t_ns_;
  last_truth_ = truth_between(prev, now, next_t_ns_);
  last_truth_.t_ns = next_t_ns_;
  history_.record(ev.seq, last_truth_);
  ++next_seq_;
  next_t_ns_ = trigger_time_ns(next_seq_);
  return ev;
}

}  // namespace navbox::sim
