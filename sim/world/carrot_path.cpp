#include "sim/world/carrot_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace navbox::sim {

void CarrotPath::reset(double t_s, const PoseYaw& at) {
  count_ = 0;
  cursor_ = 0;
  add_knot(t_s, at);
}

void CarrotPath::add_knot(double t_s, const PoseYaw& at) {
  if (count_ >= kCapacity) throw std::length_error("CarrotPath: knot capacity exceeded");
  if (count_ > 0 && t_s < end_time_s())
    throw std::invalid_argument("CarrotPath: knot time decreases");
  knots_t_s_[static_cast<std::size_t>(count_)] = t_s;
  knots_[static_cast<std::size_t>(count_)] = at;
  ++count_;
}

double CarrotPath::add_segment(const PoseYaw& to_in, double speed_mps, double yaw_rate_radps,
                               bool shortest_yaw) {
  const PoseYaw from = last();
  PoseYaw to = to_in;
  if (shortest_yaw) {
    const double two_pi = 2.0 * std::numbers::pi;
    to(3) = from(3) + std::remainder(to(3) - from(3), two_pi);
  }
  const double dist_m = (to.head<3>() - from.head<3>()).norm();
  const double dyaw_rad = std::abs(to(3) - from(3));
  const double duration_s = std::max(dist_m / speed_mps, dyaw_rad / yaw_rate_radps);
  const double t_end = end_time_s() + duration_s;
  add_knot(t_end, to);
  return t_end;
}

double CarrotPath::add_hold(double hold_s) {
  const PoseYaw v = last();
  add_knot(end_time_s() + hold_s, v);
  return end_time_s();
}

PoseYaw CarrotPath::at(double t_s) const {
  if (t_s <= knots_t_s_[0]) return knots_[0];
  if (t_s >= end_time_s()) return last();
  int i = std::clamp(cursor_, 0, count_ - 2);
  while (i > 0 && t_s < knots_t_s_[static_cast<std::size_t>(i)]) --i;
  while (i < count_ - 2 && t_s >= knots_t_s_[static_cast<std::size_t>(i + 1)]) ++i;
  cursor_ = i;
  const auto a = static_cast<std::size_t>(i), b = a + 1;
  const double span = knots_t_s_[b] - knots_t_s_[a];
  if (span <= 0.0) return knots_[b];
  const double u = (t_s - knots_t_s_[a]) / span;
  return knots_[a] + u * (knots_[b] - knots_[a]);
}

}  // namespace navbox::sim
