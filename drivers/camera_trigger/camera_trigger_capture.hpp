// Camera trigger capture: turns GPIO edge events (any hal::GpioEdgeInput)
// into hal::TriggerEvent {line, seq, t_ns} — the clone requests of the
// LR-INS (DESIGN.md "trigger" thread) — and refuses, and counts, everything
// that is not one exposure start of a configured camera.
//
// Per edge, in this order (the first failing check rejects it):
//   1. line not configured                          -> kUnconfiguredLine
//   2. polarity not the camera's active edge          -> kWrongEdge
//      (line_seqno gaps of the kernel are counted as lost edges before this)
//   3. t_ns not after the previous active edge        -> kTimeBackwards
//   4. storm gate: before the next acceptance window
//      opens, i.e. closer than the minimum period
//      (1 - tolerance) * T to the last exposure's slot -> kTooSoon
//   5. schedule gate: outside every acceptance window
//      [t_ref + n T - tol, t_ref + n T + tol], n >= 1   -> kOffSchedule
//   6. inside a window that holds an edge closer to
//      the schedule                                    -> kSuperseded
// T = 1 / camera_rate_hz, tol = tolerance * T, t_ref = the schedule slot of
// the last exposure. The edge closest to the schedule inside a window is the
// exposure; it is handed on when the window closes (a later edge or the
// clock passing its end) or at once when it lies within early_accept * T of
// the schedule (a hardware-timed trigger does: its jitter is microseconds).
// One exposure per window, windows T apart: the output rate is bounded by
// the camera rate whatever the input rate (a 10x storm included), and the
// schedule reference is never dragged by glitches (closest wins).
//
// Sequence rule (kept equal to the companion's image counter, which counts
// every exposure the camera made): seq is the capture's count of exposures
// on the line, 1 for the first; an exposure in slot n advances it by n, so
// exposures whose edges were lost (kernel FIFO overflow) still count (n - 1
// is added to missed_exposures). The first edge locks the schedule. If more
// than max_gap_periods pass without an exposure the camera is taken to have
// stopped (its images stopped too): the next edge re-locks with n = 1
// (counted in relocks). t_ref follows each exposure with gain phase_gain to
// track the drift between the camera's clock and ours.
// Limitation: the lock is taken on the first edge, which must be the
// camera's first exposure for seq to equal the image counter. A storm that
// is already raging at start-up may lock on a glitch: the exposures handed on
// are then glitches (times off by up to half a period) until the storm stops
// and, max_gap_periods later, the real trigger re-locks the schedule.
//
// Time base: the clock given to the capture must be the clock of the edge
// timestamps (the GPIO uAPI's default event clock, CLOCK_MONOTONIC, on the
// boards; the VirtualClock in lock-step simulation).
//
// RT use: step() does at most one wait_edge and never allocates; classify()
// and flush() are the pure per-edge and per-time logic.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/gpio_edge_input.hpp"
#include "hal/interfaces/trigger_event.hpp"

namespace navbox::drivers {

struct TriggerLineConfig {
  std::uint32_t line = 0;                      ///< GPIO line offset of the camera's trigger
  hal::Edge active_edge = hal::Edge::kRising;  ///< edge that marks the exposure start
  double camera_rate_hz = 9.5;                 ///< nominal trigger rate
};

struct CameraTriggerOptions {
  /// Half-width of the acceptance window, fraction of the period (0, 0.5).
  double tolerance = 0.1;
  /// An edge this close to the schedule (fraction of the period, < tolerance)
  /// is handed on at once instead of at the end of its window.
  double early_accept = 0.005;
  /// Weight of the newest exposure in the schedule reference (0, 1].
  double phase_gain = 0.25;
  /// A pause longer than this many periods is a camera restart (re-lock).
  double max_gap_periods = 5.0;
};

enum class TriggerRejection : std::uint8_t {
  kUnconfiguredLine,
  kWrongEdge,
  kTimeBackwards,
  kTooSoon,      ///< trigger storm: inside the minimum period
  kOffSchedule,  ///< outside every acceptance window of the camera schedule
  kSuperseded,   ///< inside a window, but another edge there is closer to the schedule
  kCount
};

[[nodiscard]] const char* trigger_rejection_name(TriggerRejection r);

struct TriggerLineCounters {
  std::uint64_t accepted = 0;          ///< exposures handed on
  std::uint64_t lost_edges = 0;        ///< line_seqno gaps (kernel FIFO overflow)
  std::uint64_t missed_exposures = 0;  ///< seq advanced by more than one
  std::uint64_t relocks = 0;           ///< camera restarts
  std::array<std::uint64_t, std::size_t(TriggerRejection::kCount)> rejected{};
  [[nodiscard]] std::uint64_t operator[](TriggerRejection r) const {
    return rejected[std::size_t(r)];
  }
};

struct CameraTriggerCounters {
  std::uint64_t device_errors = 0;       ///< wait_edge failed other than by timeout
  std::uint64_t malformed_records = 0;   ///< of which kMalformed
  std::uint64_t request_seqno_gaps = 0;  ///< edges lost over the whole request
  std::uint64_t unconfigured_line = 0;   ///< kUnconfiguredLine (no line to count it on)
};

/// What one edge (or one step) came to.
enum class CaptureOutcome : std::uint8_t {
  kExposure,    ///< an exposure is handed on
  kPending,     ///< the edge is the best candidate of its window so far
  kRejected,    ///< the edge was refused (and counted)
  kNoEdge,      ///< timeout, nothing to hand on
  kDeviceError  ///< the GPIO input failed (counted)
};

class CameraTriggerCapture {
 public:
  static constexpr std::size_t kMaxLines = 4;

  /// lines: 1..kMaxLines cameras on distinct lines with rate > 0; clock: the
  /// time base of the edge timestamps (closes windows when no edge comes).
  /// Check configuration_error() (nullptr when valid); an invalid capture
  /// rejects every edge as kUnconfiguredLine.
  CameraTriggerCapture(std::span<const TriggerLineConfig> lines, const hal::Clock& clock,
                       const CameraTriggerOptions& options = {});

  [[nodiscard]] const char* configuration_error() const { return config_error_; }

  /// Hands on an exposure whose window has closed, or waits (at most until
  /// timeout_ns or the end of an open window) for one edge and classifies it.
  /// kExposure: `exposure` is filled. kDeviceError: `status` says why.
  CaptureOutcome step(hal::GpioEdgeInput& input, std::int64_t timeout_ns,
                      hal::TriggerEvent& exposure, hal::Status& status);

  /// Per-edge logic. kExposure when an exposure is handed on (this edge, or
  /// the best one of a window this edge closed).
  CaptureOutcome classify(const hal::EdgeEvent& edge, hal::TriggerEvent& exposure);
  /// Hands on the best edge of a window that ended before now_ns, if any.
  bool flush(std::int64_t now_ns, hal::TriggerEvent& exposure);

  [[nodiscard]] const CameraTriggerCounters& counters() const { return counters_; }
  /// Counters of a configured line (nullptr for another line).
  [[nodiscard]] const TriggerLineCounters* line_counters(std::uint32_t line) const;
  /// Sum of a rejection over all lines (kUnconfiguredLine included).
  [[nodiscard]] std::uint64_t rejected(TriggerRejection r) const;

 private:
  struct Candidate {
    bool active = false;
    bool relock = false;  ///< hand on at the next step (camera restart)
    std::int64_t t_ns = 0;
    std::int64_t slot = 0;     ///< n: periods after t_ref
    double residual_ns = 0.0;  ///< t - (t_ref + n T)
    std::int64_t window_end_ns = 0;
  };
  struct LineState {
    TriggerLineConfig config;
    double period_ns = 0.0;
    double tolerance_ns = 0.0;
    double early_ns = 0.0;
    bool have_edge = false;  ///< an edge of either polarity was seen
    std::uint32_t last_line_seqno = 0;
    bool have_active_edge = false;  ///< an active edge passed the time check
    std::int64_t last_edge_ns = 0;  ///< its time
    bool locked = false;            ///< an exposure was handed on: t_ref valid
    double t_ref_ns = 0.0;          ///< schedule slot of the last exposure (filtered)
    std::int64_t last_exposure_ns = 0;
    std::uint64_t seq = 0;
    Candidate pending;
    TriggerLineCounters counters;
  };

  LineState* find(std::uint32_t line);
  static CaptureOutcome reject(LineState& s, TriggerRejection r);
  /// Hands on `c` as the next exposure of line s.
  void emit(LineState& s, const Candidate& c, hal::TriggerEvent& exposure);
  // The steps of classify(), in its order.
  /// Request-wide sequence: any gap is an edge the kernel dropped.
  void count_request_gap(const hal::EdgeEvent& edge);
  /// Per-line sequence over both polarities: gaps are lost edges.
  static void count_lost_edges(LineState& s, const hal::EdgeEvent& edge);
  /// The first exposure of a line locks its schedule.
  CaptureOutcome lock_schedule(LineState& s, const hal::EdgeEvent& edge,
                               hal::TriggerEvent& exposure);
  /// An edge past the end of the open window closes it: its best edge is the
  /// exposure of that slot. True if it was handed on.
  bool close_passed_window(LineState& s, std::int64_t t_ns, hal::TriggerEvent& exposure);
  /// An edge after more than max_gap_periods: the camera restarted, the edge
  /// is slot 1 of a new phase (handed on now, or at the next step() when
  /// this edge already closed a window).
  CaptureOutcome relock(LineState& s, const hal::EdgeEvent& edge, bool emitted,
                        hal::TriggerEvent& exposure);
  /// The edge on the schedule: too soon or off its slot is rejected; else it
  /// opens its slot's window or competes in the open one, and is handed on at
  /// once within early_accept (unless this edge already closed a window).
  CaptureOutcome schedule_edge(LineState& s, const hal::EdgeEvent& edge, bool emitted,
                               hal::TriggerEvent& exposure);
  /// The edge as its window's candidate: opens the window, or replaces the
  /// pending edge if closer to the slot (kPending) or loses to it (kRejected).
  static CaptureOutcome offer_to_window(LineState& s, std::int64_t t_ns, std::int64_t slot,
                                        double residual_ns);
  /// The earliest end of an open window over all lines (INT64_MAX if none).
  [[nodiscard]] std::int64_t earliest_window_end_ns() const;

  const char* config_error_ = nullptr;
  const hal::Clock& clock_;
  CameraTriggerOptions options_;
  std::array<LineState, kMaxLines> lines_{};
  std::size_t line_count_ = 0;
  bool have_request_seqno_ = false;
  std::uint32_t last_request_seqno_ = 0;
  CameraTriggerCounters counters_{};
};

}  // namespace navbox::drivers
