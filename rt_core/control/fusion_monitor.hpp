// The fusion monitor: the trigger of the emergency landing "if a data fusion
// divergence has been detected" (Paper 2 §2.2), i.e. when the fusion diverges
// or dies. The control thread gives it one FusionHealthSample per cycle
// (100 Hz) and gets the failure, if any, to hand to the state machine.
//
// Checks, in the order a failure is reported when several hold:
//   kNotFinite         NaN/Inf in p, v, q, a or in the sigmas, or |q| not 1
//   kFilterUnhealthy   the filter's own health flag is down
//   kCovarianceBlowUp  position / velocity 1 sigma above its bound (or < 0)
//   kImuSilent         now - last IMU sample     > max_imu_silence_s
//   kFusionSilent      now - last filter cycle   > max_filter_silence_s
//   kInnovationMonitor of the last innovation_window delta poses (accepted +
//                      rejected by the chi^2 gate), at least
//                      max_rejected_fraction rejected
//   kOdometryLost      airborne and the odometry source is gone (its DDS
//                      liveliness lapsed: the VO process died), or no delta
//                      pose accepted for odometry_timeout_s (counted from the
//                      later of the last acceptance and becoming airborne:
//                      a VO that runs but sees nothing)
//   kAutopilotLost     drivers::LinkState::kLost
// Latency at a 100 Hz control rate: NaN, health flag, covariance, autopilot,
// odometry source gone: the cycle that sees it (<= 10 ms; a dead VO process
// is seen after its 200 ms liveliness lease); silences: threshold + one cycle
// (with the defaults 0.11 s and 0.21 s), inside the 0.5 s in which the
// emergency landing must begin. A VO that runs but delivers nothing is given
// odometry_timeout_s (1.5 s: dropouts of half a second are normal).
//
// The delta-pose counters are the filter's cumulative ones; the monitor takes
// their increments each cycle. Within one cycle the order of acceptances and
// rejections is unknown: acceptances enter the window first, rejections last,
// so that a burst of rejections is never hidden behind older acceptances. A
// counter that goes down (filter re-initialized) re-baselines the window.
//
// A sample whose t_s is not finite or earlier than the previous one is
// evaluated at the previous valid time (counted): the checks that need no
// time still run. Fixed-size window, no allocation, no exceptions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "rt_core/control/control_types.hpp"
#include "rt_core/control/flight_state.hpp"

namespace navbox::control {

/// What the monitor reads each control cycle.
struct FusionHealthSample {
  double t_s = 0.0;                     ///< control instant
  EstimateSample estimate;              ///< the fusion's direct state at t_s
  double sigma_p_m = 0.0;               ///< largest position 1 sigma (sqrt of P's diagonal)
  double sigma_v_mps = 0.0;             ///< largest velocity 1 sigma
  double last_filter_cycle_t_s = 0.0;   ///< end of the filter's last cycle
  double last_imu_t_s = 0.0;            ///< last IMU sample that reached the strapdown
  std::uint64_t odometry_accepted = 0;  ///< cumulative delta-pose updates accepted
  std::uint64_t odometry_rejected = 0;  ///< cumulative delta poses rejected by the chi^2 gate
  bool filter_healthy = true;        ///< the filter's own flag (initialized, no numerical failure)
  bool airborne = false;             ///< delta poses are expected (taking off, flying, landing)
  /// The odometry source is alive (navbox-rt: the VO writer's DDS liveliness,
  /// lease 200 ms, messages/QOS.md); false: the VO process is gone.
  bool odometry_alive = true;
  bool autopilot_link_lost = false;  ///< drivers::LinkState::kLost
};

struct FusionMonitorOptions {
  /// Position 1 sigma beyond which the estimate cannot hold the vehicle in a
  /// room (VO-aided flight keeps it at centimetres to decimetres).
  double max_sigma_p_m = 2.0;
  /// Velocity 1 sigma beyond which the position loop is blind (VO-aided: a
  /// few cm/s; IMU-only dead reckoning passes 1 m/s within seconds).
  double max_sigma_v_mps = 1.0;
  /// Filter runs at 100 Hz: 20 missed cycles.
  double max_filter_silence_s = 0.2;
  /// IMU at 1 kHz: 100 missing samples (the driver drops single bad ones).
  double max_imu_silence_s = 0.1;
  /// Delta poses judged together (14.6 Hz VO: about 0.7 s); <= kMaxInnovationWindow.
  std::size_t innovation_window = 10;
  /// Fraction of the window rejected that means filter and VO disagree.
  double max_rejected_fraction = 0.8;
  /// No delta pose accepted for this long while airborne: IMU-only flight.
  double odometry_timeout_s = 1.5;
  /// Tolerated | |q| - 1 | of the attitude quaternion.
  double max_quaternion_norm_error = 1e-3;
};

struct FusionMonitorCounters {
  std::uint64_t samples = 0;
  std::uint64_t bad_times = 0;       ///< samples evaluated at the previous valid time
  std::uint64_t counter_resets = 0;  ///< delta-pose counters went down
  std::uint64_t failed_samples = 0;  ///< samples with a failure
  std::array<std::uint64_t, kFusionFailureCount> failures{};  ///< by kind (the reported one)
};

class FusionMonitor {
 public:
  static constexpr std::size_t kMaxInnovationWindow = 64;

  explicit FusionMonitor(const FusionMonitorOptions& options = {});

  /// Evaluates one sample; the failure found (highest in the order above).
  std::optional<FusionFailure> check(const FusionHealthSample& sample);

  /// Forgets the window, the odometry timer and the latched failure (the
  /// fusion was re-initialized).
  void reset();

  /// The first failure since construction / reset(), and when.
  [[nodiscard]] std::optional<FusionFailure> first_failure() const { return first_failure_; }
  [[nodiscard]] double first_failure_t_s() const { return first_failure_t_s_; }
  /// Rejected fraction of the current window (0 while not full).
  [[nodiscard]] double rejected_fraction() const;
  [[nodiscard]] std::size_t window_size() const { return window_count_; }
  [[nodiscard]] const FusionMonitorOptions& options() const { return options_; }
  [[nodiscard]] const FusionMonitorCounters& counters() const { return counters_; }

 private:
  /// One delta-pose outcome into the window (true: rejected).
  void push_outcome(bool rejected);
  void update_window(const FusionHealthSample& s, double t_s);
  [[nodiscard]] std::optional<FusionFailure> evaluate(const FusionHealthSample& s,
                                                      double t_s) const;

  FusionMonitorOptions options_;
  std::array<bool, kMaxInnovationWindow> window_{};  ///< ring of outcomes, true = rejected
  std::size_t window_head_ = 0;
  std::size_t window_count_ = 0;
  std::size_t window_rejected_ = 0;
  bool have_counters_ = false;
  std::uint64_t last_accepted_ = 0;
  std::uint64_t last_rejected_ = 0;
  bool have_time_ = false;
  double last_t_s_ = 0.0;
  bool was_airborne_ = false;
  double odometry_since_s_ = 0.0;  ///< later of last acceptance and becoming airborne
  std::optional<FusionFailure> first_failure_;
  double first_failure_t_s_ = 0.0;
  FusionMonitorCounters counters_;
};

}  // namespace navbox::control
