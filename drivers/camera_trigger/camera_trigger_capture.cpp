// CameraTriggerCapture: GPIO edges -> camera exposures (see the header for
// the validation order, the acceptance windows and the sequence rule).
#include "drivers/camera_trigger/camera_trigger_capture.hpp"

#include <cmath>
#include <limits>

namespace navbox::drivers {

const char* trigger_rejection_name(TriggerRejection r) {
  switch (r) {
    case TriggerRejection::kUnconfiguredLine:
      return "unconfigured_line";
    case TriggerRejection::kWrongEdge:
      return "wrong_edge";
    case TriggerRejection::kTimeBackwards:
      return "time_backwards";
    case TriggerRejection::kTooSoon:
      return "too_soon";
    case TriggerRejection::kOffSchedule:
      return "off_schedule";
    case TriggerRejection::kSuperseded:
      return "superseded";
    case TriggerRejection::kCount:
      break;
  }
  return "unknown";
}

CameraTriggerCapture::CameraTriggerCapture(std::span<const TriggerLineConfig> lines,
                                           const hal::Clock& clock,
                                           const CameraTriggerOptions& options)
    : clock_(clock), options_(options) {
  if (lines.empty() || lines.size() > kMaxLines) {
    config_error_ = "camera trigger: configure 1..4 trigger lines";
    return;
  }
  if (!(options.tolerance > 0.0 && options.tolerance < 0.5)) {
    config_error_ = "camera trigger: tolerance must be in (0, 0.5) of the period";
    return;
  }
  if (!(options.early_accept >= 0.0 && options.early_accept < options.tolerance)) {
    config_error_ = "camera trigger: early_accept must be in [0, tolerance)";
    return;
  }
  if (!(options.phase_gain > 0.0 && options.phase_gain <= 1.0)) {
    config_error_ = "camera trigger: phase_gain must be in (0, 1]";
    return;
  }
  if (!(options.max_gap_periods >= 2.0)) {
    config_error_ = "camera trigger: max_gap_periods must be at least 2";
    return;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double rate = lines[i].camera_rate_hz;
    if (!(rate > 0.0 && rate <= 10'000.0)) {
      config_error_ = "camera trigger: camera_rate_hz must be in (0, 10000]";
      return;
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (lines[j].line == lines[i].line) {
        config_error_ = "camera trigger: a line is configured twice";
        return;
      }
    }
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    LineState& s = lines_[i];
    s.config = lines[i];
    s.period_ns = 1e9 / lines[i].camera_rate_hz;
    s.tolerance_ns = options.tolerance * s.period_ns;
    s.early_ns = options.early_accept * s.period_ns;
  }
  line_count_ = lines.size();
}

CameraTriggerCapture::LineState* CameraTriggerCapture::find(std::uint32_t line) {
  for (std::size_t i = 0; i < line_count_; ++i) {
    if (lines_[i].config.line == line) return &lines_[i];
  }
  return nullptr;
}

const TriggerLineCounters* CameraTriggerCapture::line_counters(std::uint32_t line) const {
  for (std::size_t i = 0; i < line_count_; ++i) {
    if (lines_[i].config.line == line) return &lines_[i].counters;
  }
  return nullptr;
}

std::uint64_t CameraTriggerCapture::rejected(TriggerRejection r) const {
  std::uint64_t total = r == TriggerRejection::kUnconfiguredLine ? counters_.unconfigured_line : 0;
  for (std::size_t i = 0; i < line_count_; ++i) total += lines_[i].counters[r];
  return total;
}

CaptureOutcome CameraTriggerCapture::reject(LineState& s, TriggerRejection r) {
  ++s.counters.rejected[std::size_t(r)];
  return CaptureOutcome::kRejected;
}

void CameraTriggerCapture::emit(LineState& s, const Candidate& c,
                                hal::TriggerEvent& exposure) {
  const bool restart = !s.locked || c.relock;
  const std::int64_t advance = restart ? 1 : c.slot;
  s.seq += static_cast<std::uint64_t>(advance);
  s.counters.missed_exposures += static_cast<std::uint64_t>(advance - 1);
  ++s.counters.accepted;
  if (restart) {
    s.t_ref_ns = static_cast<double>(c.t_ns);
  } else {
    s.t_ref_ns += static_cast<double>(c.slot) * s.period_ns + options_.phase_gain * c.residual_ns;
  }
  s.locked = true;
  s.last_exposure_ns = c.t_ns;
  exposure.line = s.config.line;
  exposure.seq = s.seq;
  exposure.t_ns = c.t_ns;
}

void CameraTriggerCapture::count_request_gap(const hal::EdgeEvent& edge) {
  if (have_request_seqno_ && edge.seqno != last_request_seqno_ + 1U) {
    const std::uint32_t gap = edge.seqno - last_request_seqno_ - 1U;  // modular
    if (gap < 0x8000'0000U) counters_.request_seqno_gaps += gap;
  }
  have_request_seqno_ = true;
  last_request_seqno_ = edge.seqno;
}

void CameraTriggerCapture::count_lost_edges(LineState& s, const hal::EdgeEvent& edge) {
  if (s.have_edge && edge.line_seqno != s.last_line_seqno + 1U) {
    const std::uint32_t gap = edge.line_seqno - s.last_line_seqno - 1U;
    if (gap < 0x8000'0000U) s.counters.lost_edges += gap;
  }
  s.have_edge = true;
  s.last_line_seqno = edge.line_seqno;
}

CaptureOutcome CameraTriggerCapture::lock_schedule(LineState& s, const hal::EdgeEvent& edge,
                                                   hal::TriggerEvent& exposure) {
  Candidate first;
  first.t_ns = edge.t_ns;
  emit(s, first, exposure);
  return CaptureOutcome::kExposure;
}

bool CameraTriggerCapture::close_passed_window(LineState& s, std::int64_t t_ns,
                                               hal::TriggerEvent& exposure) {
  if (!(s.pending.active && t_ns > s.pending.window_end_ns)) return false;
  const Candidate closed = s.pending;
  s.pending.active = false;
  emit(s, closed, exposure);
  return true;
}

CaptureOutcome CameraTriggerCapture::relock(LineState& s, const hal::EdgeEvent& edge, bool emitted,
                                            hal::TriggerEvent& exposure) {
  ++s.counters.relocks;  // camera stopped and restarted: n = 1, new phase
  Candidate restart;
  restart.active = true;
  restart.relock = true;
  restart.t_ns = edge.t_ns;
  restart.slot = 1;
  restart.window_end_ns = edge.t_ns;
  if (!emitted) {
    emit(s, restart, exposure);
    return CaptureOutcome::kExposure;
  }
  s.pending = restart;  // handed on by the next step()/flush()
  return CaptureOutcome::kExposure;
}

CaptureOutcome CameraTriggerCapture::offer_to_window(LineState& s, std::int64_t t_ns,
                                                     std::int64_t slot, double residual_ns) {
  if (s.pending.active) {
    // Same window (an edge past its end closed it before): closest wins.
    ++s.counters.rejected[std::size_t(TriggerRejection::kSuperseded)];
    if (std::fabs(residual_ns) < std::fabs(s.pending.residual_ns)) {
      s.pending.t_ns = t_ns;
      s.pending.residual_ns = residual_ns;
      return CaptureOutcome::kPending;
    }
    return CaptureOutcome::kRejected;
  }
  s.pending.active = true;
  s.pending.relock = false;
  s.pending.t_ns = t_ns;
  s.pending.slot = slot;
  s.pending.residual_ns = residual_ns;
  s.pending.window_end_ns =
      std::llround(s.t_ref_ns + static_cast<double>(slot) * s.period_ns + s.tolerance_ns);
  return CaptureOutcome::kPending;
}

CaptureOutcome CameraTriggerCapture::schedule_edge(LineState& s, const hal::EdgeEvent& edge,
                                                   bool emitted, hal::TriggerEvent& exposure) {
  const double t = static_cast<double>(edge.t_ns);
  const double since_ref_ns = t - s.t_ref_ns;
  if (since_ref_ns < s.period_ns - s.tolerance_ns) return reject(s, TriggerRejection::kTooSoon);
  const std::int64_t slot = std::llround(since_ref_ns / s.period_ns);
  const double residual_ns = t - (s.t_ref_ns + static_cast<double>(slot) * s.period_ns);
  if (std::fabs(residual_ns) > s.tolerance_ns) return reject(s, TriggerRejection::kOffSchedule);
  const CaptureOutcome edge_outcome = offer_to_window(s, edge.t_ns, slot, residual_ns);
  if (!emitted && std::fabs(s.pending.residual_ns) <= s.early_ns) {
    const Candidate on_time = s.pending;
    s.pending.active = false;
    emit(s, on_time, exposure);
    return CaptureOutcome::kExposure;
  }
  return edge_outcome;
}

CaptureOutcome CameraTriggerCapture::classify(const hal::EdgeEvent& edge,
                                              hal::TriggerEvent& exposure) {
  count_request_gap(edge);
  LineState* found = find(edge.line);
  if (found == nullptr) {
    ++counters_.unconfigured_line;
    return CaptureOutcome::kRejected;
  }
  LineState& s = *found;
  count_lost_edges(s, edge);

  if (edge.edge != s.config.active_edge) return reject(s, TriggerRejection::kWrongEdge);
  if (s.have_active_edge && edge.t_ns <= s.last_edge_ns) {
    return reject(s, TriggerRejection::kTimeBackwards);
  }
  s.have_active_edge = true;
  s.last_edge_ns = edge.t_ns;

  if (!s.locked) return lock_schedule(s, edge, exposure);
  const bool emitted = close_passed_window(s, edge.t_ns, exposure);
  if (static_cast<double>(edge.t_ns - s.last_exposure_ns) >
      options_.max_gap_periods * s.period_ns) {
    return relock(s, edge, emitted, exposure);
  }
  // An exposure this edge closed is what the edge comes to, whatever the edge.
  const CaptureOutcome edge_outcome = schedule_edge(s, edge, emitted, exposure);
  return emitted ? CaptureOutcome::kExposure : edge_outcome;
}

bool CameraTriggerCapture::flush(std::int64_t now_ns, hal::TriggerEvent& exposure) {
  for (std::size_t i = 0; i < line_count_; ++i) {
    LineState& s = lines_[i];
    if (s.pending.active && (s.pending.relock || now_ns > s.pending.window_end_ns)) {
      const Candidate closed = s.pending;
      s.pending.active = false;
      emit(s, closed, exposure);
      return true;
    }
  }
  return false;
}

std::int64_t CameraTriggerCapture::earliest_window_end_ns() const {
  std::int64_t end = std::numeric_limits<std::int64_t>::max();
  for (std::size_t i = 0; i < line_count_; ++i) {
    const Candidate& c = lines_[i].pending;
    if (c.active && c.window_end_ns < end) end = c.window_end_ns;
  }
  return end;
}

CaptureOutcome CameraTriggerCapture::step(hal::GpioEdgeInput& input, std::int64_t timeout_ns,
                                          hal::TriggerEvent& exposure, hal::Status& status) {
  status = hal::Status::success();
  std::int64_t now_ns = clock_.now_ns();
  if (flush(now_ns, exposure)) return CaptureOutcome::kExposure;
  // Wake up no later than just after the end of an open window.
  const std::int64_t end_ns = earliest_window_end_ns();
  if (end_ns != std::numeric_limits<std::int64_t>::max()) {
    const std::int64_t until_ns = end_ns > now_ns ? end_ns - now_ns + 1 : 0;
    if (timeout_ns < 0 || until_ns < timeout_ns) timeout_ns = until_ns;
  }
  hal::EdgeEvent edge;
  status = input.wait_edge(timeout_ns, edge);
  if (status.code == hal::Errc::kTimeout) {
    now_ns = clock_.now_ns();
    if (flush(now_ns, exposure)) {
      status = hal::Status::success();
      return CaptureOutcome::kExposure;
    }
    return CaptureOutcome::kNoEdge;
  }
  if (!status.ok()) {
    ++counters_.device_errors;
    if (status.code == hal::Errc::kMalformed) ++counters_.malformed_records;
    return CaptureOutcome::kDeviceError;
  }
  return classify(edge, exposure);
}

}  // namespace navbox::drivers
