// Reference generator of the control thread (Paper 3 §4.5, Fig. 11; Paper 2
// §2.2): a list of waypoints becomes a smooth reference (position, velocity,
// acceleration, yaw) for the position controller, in three steps each period:
//
//  1. Waypoint monitor (waypoint_monitor.hpp): the current waypoint is
//     reached when the estimate has stayed within the mode's radius for its
//     dwell time; the next segment then starts from the interpolation point
//     (the reached waypoint, unless the vehicle got inside the radius before
//     the point arrived: then the corner is cut inside the radius).
//  2. Path interpolation (path_interpolator.hpp): the interpolation point
//     moves along the straight segment at v(|x~|) = sat((1 - |x~|/R)^2) v_max,
//     x~ = reference output - estimate, 0 beyond R, with the vertical part of
//     the speed limited as well; the yaw interpolation point turns toward the
//     waypoint's yaw (the short way) at the mode's yaw rate.
//  3. Reference filter (reference_lowpass.hpp): lambda^M / (s + lambda)^M,
//     M = 4, on the interpolation point; a 2nd-order chain on the (unwrapped)
//     yaw. The filter is stepped with the exact solution for the point's
//     linear motion within the period, so |velocity| <= v_max exactly.
//
// Each waypoint carries the flight mode of the segment that leads to it
// (Paper 2: flight modes per path segment); a mode switch keeps position,
// velocity and acceleration continuous (the filter's bandwidth change keeps
// the output derivatives). hold() flies to one point (take-off target, hover)
// and land_at() descends to the ground at a limited vertical speed, both in a
// mode (careful by default) and watched by the same monitor (target_reached()).
//
// Reference switch of the fusion (change_frame): every position
// x' = R^T (x - p_ref), every vector v' = R^T v, yaw' = yaw - yaw(R), applied
// to the waypoints, the interpolation point and every filter state, so the
// output is the same physical trajectory. R must be a rotation about N's z
// (yaw-only or identity switch): the vertical speed limit and the yaw are
// defined about that axis.
//
// Fixed capacity (kMaxWaypoints), no allocation, no exceptions. Bad input is
// refused (set_path's PathRefusal, false from hold/land_at/reset_to/
// change_frame) or, in update(), answered with the previous output, counted.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "rt_core/control/control_types.hpp"
#include "rt_core/control/flight_mode.hpp"
#include "rt_core/control/path_interpolator.hpp"
#include "rt_core/control/reference_lowpass.hpp"
#include "rt_core/control/waypoint_monitor.hpp"

namespace navbox::control {

/// One waypoint; `mode` is the flight mode of the segment that ends here.
struct Waypoint {
  Eigen::Vector3d p_nav_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  FlightModeId mode = FlightModeId::kCareful;
};

enum class PathRefusal : std::uint8_t {
  kNone,         ///< accepted
  kEmpty,        ///< no waypoint
  kTooLong,      ///< more than ReferenceGenerator::kMaxWaypoints
  kNotFinite,    ///< a position or yaw is NaN/Inf
  kUnknownMode,  ///< a mode id outside FlightModeId
};

/// What the reference is doing.
enum class ReferenceActivity : std::uint8_t {
  kHold,     ///< flying to / hovering at one point
  kPath,     ///< flying a waypoint list (complete: hovering at its last point)
  kLanding,  ///< descending to the ground point
};

struct ReferenceGeneratorCounters {
  std::uint64_t updates = 0;
  std::uint64_t rejected_updates = 0;  ///< non-finite estimate or dt <= 0: previous output
  std::uint64_t accepted_paths = 0;
  std::uint64_t refused_paths = 0;
  std::uint64_t waypoints_reached = 0;
  std::uint64_t refused_commands = 0;  ///< hold/land_at/reset_to/change_frame refused
};

class ReferenceGenerator {
 public:
  static constexpr std::size_t kMaxWaypoints = 64;
  static constexpr int kFilterOrder = 4;     ///< M of Paper 3 (M > 3)
  static constexpr int kYawFilterOrder = 2;  ///< the yaw needs no acceleration

  /// An invalid table is refused: the defaults are used, modes_refused() tells.
  /// Starts at rest at the origin with yaw 0 (call reset_to before flying).
  explicit ReferenceGenerator(const FlightModeTable& modes = FlightModeTable{});

  /// Fly the waypoints in order, starting from the current interpolation
  /// point (no jump: a new path may replace one in flight). A refused path
  /// changes nothing.
  PathRefusal set_path(std::span<const Waypoint> waypoints);

  /// Fly to p and hover there (take-off target, stop); the path is dropped.
  bool hold(const Eigen::Vector3d& p_nav_m, double yaw_rad,
            FlightModeId mode = FlightModeId::kCareful);

  /// Descend along a straight line to p_ground at a vertical speed of at most
  /// descent_speed_mps (and the mode's); the yaw target is kept. The speed
  /// law still applies, so the point stops about R below where the vehicle
  /// sits on the ground when p_ground is below it.
  bool land_at(const Eigen::Vector3d& p_ground_nav_m, double descent_speed_mps,
               FlightModeId mode = FlightModeId::kCareful);

  /// Everything at rest at p, yaw (the vehicle was moved while landed): filter
  /// states, interpolation point, target; path dropped; careful mode.
  bool reset_to(const Eigen::Vector3d& p_nav_m, double yaw_rad);

  /// One period with the fusion's estimate (only its position is used).
  ReferenceSample update(const EstimateSample& estimate, double dt_s);

  /// Reference switch: see the header comment. False (nothing changed) for a
  /// rotation that is not about z or a non-finite p_ref.
  bool change_frame(const Eigen::Matrix3d& r_apply, const Eigen::Vector3d& p_ref_nav_m);

  /// The last waypoint of the current path has been reached.
  [[nodiscard]] bool path_complete() const {
    return activity_ == ReferenceActivity::kPath && path_complete_;
  }
  /// The current target (waypoint, hold or landing point) has been reached.
  [[nodiscard]] bool target_reached() const { return monitor_.reached(); }
  /// Index of the waypoint being flown to (the last one once complete).
  [[nodiscard]] std::size_t current_waypoint() const { return current_; }
  [[nodiscard]] std::size_t path_size() const { return path_size_; }
  [[nodiscard]] const Waypoint& waypoint(std::size_t i) const { return path_[i]; }
  [[nodiscard]] ReferenceActivity activity() const { return activity_; }
  [[nodiscard]] FlightModeId active_mode() const { return mode_; }
  [[nodiscard]] const FlightModeTable& modes() const { return modes_; }
  [[nodiscard]] bool modes_refused() const { return modes_refused_; }
  [[nodiscard]] const Eigen::Vector3d& target_nav_m() const { return target_nav_m_; }
  [[nodiscard]] const Eigen::Vector3d& interpolation_point_nav_m() const {
    return interpolator_.point_nav_m();
  }
  /// Speed of the interpolation point in the last update.
  [[nodiscard]] double interpolation_speed_mps() const { return speed_mps_; }
  [[nodiscard]] const ReferenceSample& last_output() const { return out_; }
  [[nodiscard]] const ReferenceGeneratorCounters& counters() const { return counters_; }
  [[nodiscard]] const ReferenceLowpass<kFilterOrder>& position_filter() const {
    return position_filter_;
  }

 private:
  void begin_target(const Eigen::Vector3d& p_nav_m, double yaw_rad, FlightModeId mode,
                    double max_vertical_speed_mps);
  void use_mode(FlightModeId mode);
  void recentre_yaw();
  void refresh_output();

  FlightModeTable modes_;
  bool modes_refused_ = false;
  std::array<Waypoint, kMaxWaypoints> path_{};
  std::size_t path_size_ = 0;
  std::size_t current_ = 0;
  bool path_complete_ = false;
  ReferenceActivity activity_ = ReferenceActivity::kHold;
  FlightModeId mode_ = FlightModeId::kCareful;
  Eigen::Vector3d target_nav_m_ = Eigen::Vector3d::Zero();
  double vertical_speed_limit_mps_ = 0.0;
  PathInterpolator interpolator_;
  WaypointMonitor monitor_;
  ReferenceLowpass<kFilterOrder> position_filter_;
  LowpassChain<kYawFilterOrder, 1> yaw_filter_;
  double yaw_point_rad_ = 0.0;   ///< unwrapped yaw interpolation point
  double yaw_target_rad_ = 0.0;  ///< unwrapped, within pi of the point when set
  double speed_mps_ = 0.0;
  ReferenceSample out_{};
  ReferenceGeneratorCounters counters_{};
};

}  // namespace navbox::control
