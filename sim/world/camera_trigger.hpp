// Simulated camera hardware trigger: exposures start at
//   t_k = first_trigger_ns + round((k - 1) · 1e9 / rate_hz),  k = 1, 2, ...
// on one trigger line, with seq = k. Trigger instants fall anywhere inside a
// truth tick; the true state at the instant is evaluated exactly (zero-order
// hold inside the tick, truth_between) and recorded by sequence number.
#pragma once

#include <cstdint>
#include <optional>

#include "sim/world/trigger_pose_history.hpp"
#include "sim/world/truth_state.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

struct CameraTriggerOptions {
  std::uint32_t line = 0;
  double rate_hz = 9.5;
  std::int64_t first_trigger_ns = 50'000'000;  ///< must be after the first tick start
  std::size_t history_capacity = 4096;
};

class CameraTrigger {
 public:
  explicit CameraTrigger(const CameraTriggerOptions& options);

  /// Call every truth tick with the states at the start and the end of the
  /// tick. Returns the trigger whose instant lies in (prev.t_ns, now.t_ns], if
  /// any (at most one per tick: the trigger rate must be below the tick rate).
  std::optional<estimation::TriggerEvent> update(const TruthState& prev, const TruthState& now);

  /// True state at trigger seq (nullptr if unknown or evicted from the ring).
  const TruthState* truth_at(std::uint64_t seq) const { return history_.find(seq); }
  /// Truth at the last trigger (valid once one has fired).
  const TruthState& last_truth() const { return last_truth_; }
  std::uint64_t last_seq() const { return next_seq_ - 1; }
  std::int64_t next_trigger_ns() const { return next_t_ns_; }
  const CameraTriggerOptions& options() const { return options_; }

 private:
  std::int64_t trigger_time_ns(std::uint64_t seq) const;

  CameraTriggerOptions options_;
  TriggerPoseHistory history_;
  std::uint64_t next_seq_ = 1;
  std::int64_t next_t_ns_;
  TruthState last_truth_;
};

}  // namespace navbox::sim
