#include "sim/world/prf_sensor.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/world/pose_noise.hpp"

namespace navbox::sim {

PrfSensor::PrfSensor(const PrfSensorOptions& options, std::span<const Landmark> landmarks,
                     std::uint64_t seed)
    : options_(options), rng_(seed) {
  if (landmarks.size() > kMaxLandmarks) throw std::length_error("PrfSensor: too many landmarks");
  if (options.trigger_divider == 0) throw std::invalid_argument("PrfSensor: trigger_divider 0");
  for (const Landmark& l : landmarks) landmarks_[count_++] = l;
}

int PrfSensor::on_trigger(const estimation::TriggerEvent& trigger,
                          const TruthState& body_at_trigger) {
  if (trigger.seq % options_.trigger_divider != 0) return 0;
  const CameraPose cam = camera_pose(body_at_trigger, options_.extrinsics);
  const double cos_fov = std::cos(options_.max_off_axis_rad);
  const Eigen::Matrix<double, 6, 6> covariance =
      pose_covariance(options_.sigma_pos_m, options_.sigma_att_rad);
  int n = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const Landmark& l = landmarks_[i];
    const Eigen::Vector3d p_cam_prf = cam.q_nav_cam.conjugate() * (l.p_nav_prf_m - cam.p_nav_cam_m);
    const double range = p_cam_prf.norm();
    if (range > options_.max_range_m) continue;
    if (options_.max_off_axis_rad < std::numbers::pi && p_cam_prf.z() < cos_fov * range) continue;
    estimation::PrfObservation o;
    o.landmark = l.id;
    o.line = trigger.line;
    o.seq = trigger.seq;
    o.p_cam_prf = p_cam_prf;
    o.q_cam_prf = (cam.q_nav_cam.conjugate() * l.q_nav_prf).normalized();
    if (options_.add_noise) {
      perturb_pose(o.p_cam_prf, o.q_cam_prf, options_.sigma_pos_m, options_.sigma_att_rad, rng_,
                   normal_);
    }
    o.covariance = covariance;
    queue_.push(trigger.t_ns + options_.delay_ns, o);
    ++n;
  }
  return n;
}

}  // namespace navbox::sim
