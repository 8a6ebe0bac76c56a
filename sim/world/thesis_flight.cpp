#include "sim/world/thesis_flight.hpp"

#include <array>

#include "sim/world/gravity.hpp"
#include "sim/world/seed_streams.hpp"

namespace navbox::sim {
namespace {

// Take-off, hover, square: the carrot of every tracked phase before the random part.
CarrotPath build_carrot(const ThesisFlightOptions& o, double& takeoff_end_s) {
  CarrotPath path;
  const double yaw0 = o.initial_yaw_rad;
  path.reset(0.0, PoseYaw(0.0, 0.0, 0.0, yaw0));
  path.add_hold(o.takeoff_start_s);
  takeoff_end_s = path.add_segment(PoseYaw(0.0, 0.0, o.hover_height_m, yaw0), o.takeoff_speed_mps,
                                   o.yaw_rate_radps);
  path.add_knot(o.square_start_s, path.last());

  const double s = o.square_side_m;
  const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(s, 0.0), Eigen::Vector2d(s, s),
                                               Eigen::Vector2d(0.0, s), Eigen::Vector2d(0.0, 0.0)};
  const double stop_s = o.random_start_s - o.square_settle_s;
  const double leg_s = s / o.square_speed_mps;
  const double turn_s = o.corner_turn_rad / o.yaw_rate_radps;
  for (std::size_t leg = 0;; ++leg) {
    if (path.end_time_s() + leg_s > stop_s) break;
    const Eigen::Vector2d& c = corners[leg % corners.size()];
    PoseYaw next = path.last();
    next.head<2>() = c;
    path.add_segment(next, o.square_speed_mps, o.yaw_rate_radps);
    if (o.corner_turn_rad != 0.0 && path.end_time_s() + turn_s <= stop_s) {
      next(3) += o.corner_turn_rad;
      path.add_segment(next, o.square_speed_mps, o.yaw_rate_radps);
    }
  }
  return path;
}

TruthState resting_on_ground(double yaw_rad) {
  TruthState s;
  s.q_nav_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  s.f_body_mps2 = Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
  return s;
}

}  // namespace

ThesisFlight::ThesisFlight(std::uint64_t seed, double imu_rate_hz,
                           const ThesisFlightOptions& options)
    : options_(options),
      quad_(imu_rate_hz, resting_on_ground(options.initial_yaw_rad)),
      tracker_(options.tracker),
      carrot_(build_carrot(options, takeoff_end_s_)),
      filter_(options.reference_bandwidth_radps),
      flip_(options.flip),
      random_(derive_seed(seed, SeedStream::kRandomFastReference), options.random_start_s,
              carrot_.last().head<3>(), carrot_.last()(3), options.random_fast) {
  filter_.reset(carrot_.at(0.0));
}

const TruthState& ThesisFlight::step() {
  const double t = quad_.time_s();
  const double dt = quad_.dt_s();
  const TruthState& s = quad_.state();

  HeldImuSignals held;
  if (t >= options_.random_start_s) {
    if (!random_started_) {
      random_started_ = true;
      tracker_.gains().speed_guard_mps = options_.random_speed_guard_mps;
    }
    held = tracker_.command(s, random_.at(t), dt);
  } else {
    // The filtered carrot is the reference of every tracked phase before the random part;
    // it keeps running (at hover) through the flip.
    TrackingReference ref;
    ref.p_nav_m = filter_.position().head<3>();
    ref.v_nav_mps = filter_.velocity().head<3>();
    ref.a_nav_mps2 = filter_.acceleration().head<3>();
    ref.yaw_rad = filter_.position()(3);
    filter_.step(carrot_.at(t), dt);

    if (!flip_started_ && t >= options_.flip_start_s) {
      flip_started_ = true;
      flip_.start(t, ref.yaw_rad);
    }
    if (flip_started_ && !flip_finished_ && flip_.done(t)) {
      flip_finished_ = true;
      tracker_.reset();  // hand back to the tracking loop, no stale feed-forward
    }
    if (flip_started_ && !flip_finished_) {
      held = flip_.command(s, t, dt);
    } else {
      held = tracker_.command(s, ref, dt);
    }
  }
  return quad_.advance(held);
}

ThesisPhase ThesisFlight::phase(double t_s) const {
  const double climb_end = options_.flip_start_s + options_.flip.climb_s;
  const double roll_end = climb_end + options_.flip.roll_s;
  if (t_s >= options_.random_start_s) return ThesisPhase::kRandomFast;
  if (t_s >= options_.square_start_s) return ThesisPhase::kSquare;
  if (t_s >= roll_end) return ThesisPhase::kFlipRecovery;
  if (t_s >= climb_end) return ThesisPhase::kFlipRoll;
  if (t_s >= options_.flip_start_s) return ThesisPhase::kFlipClimb;
  if (t_s >= takeoff_end_s_ + 8.0 / options_.reference_bandwidth_radps) return ThesisPhase::kHover;
  return ThesisPhase::kTakeoff;
}

const char* ThesisFlight::name(ThesisPhase phase) {
  switch (phase) {
    case ThesisPhase::kTakeoff:
      return "takeoff";
    case ThesisPhase::kHover:
      return "hover";
    case ThesisPhase::kFlipClimb:
      return "flip_climb";
    case ThesisPhase::kFlipRoll:
      return "flip_roll";
    case ThesisPhase::kFlipRecovery:
      return "flip_recovery";
    case ThesisPhase::kSquare:
      return "square";
    case ThesisPhase::kRandomFast:
      return "random_fast";
  }
  return "unknown";
}

const char* ThesisFlight::phase_name(double t_s) const { return name(phase(t_s)); }

}  // namespace navbox::sim
