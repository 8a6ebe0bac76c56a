#include "sim/world/keyframe_vo_sensor.hpp"

#include <numbers>

#include "sim/world/pose_noise.hpp"
#include "sim/world/seed_streams.hpp"

namespace navbox::sim {

KeyframeVoOptions KeyframeVoOptions::paper4_table1() {
  KeyframeVoOptions o;
  o.sigma_pos_m = 1e-3;
  o.sigma_att_rad = 0.5 * std::numbers::pi / 180.0;
  o.noise_factor_enabled = false;
  o.keyframes_enabled = false;
  return o;
}

KeyframeVoSensor::KeyframeVoSensor(const KeyframeVoOptions& options, std::uint64_t seed)
    : options_(options),
      factor_(derive_seed(seed, 1), options.noise_factor),
      rng_(derive_seed(seed, 2)) {}

double KeyframeVoSensor::noise_factor(std::int64_t t_ns) const {
  return options_.noise_factor_enabled ? factor_.at_ns(t_ns) : 1.0;
}

void KeyframeVoSensor::on_trigger(const estimation::TriggerEvent& trigger,
                                  const TruthState& body_at_trigger) {
  const Image image{trigger.seq, trigger.t_ns, camera_pose(body_at_trigger, options_.extrinsics)};
  if (keyframe_.seq == 0) {  // first image: the first keyframe, nothing to measure yet
    keyframe_ = image;
    line_ = trigger.line;
    return;
  }

  estimation::DeltaPose m;
  m.sensor = options_.sensor_id;
  m.line = line_;
  m.seq_start = keyframe_.seq;
  m.seq_end = image.seq;
  const CameraPose delta = relative_pose(keyframe_.pose, image.pose);
  m.p_c1_c2 = delta.p_nav_cam_m;
  m.q_c1_c2 = delta.q_nav_cam;

  const double s = noise_factor(trigger.t_ns);
  const double sigma_pos = options_.sigma_pos_m * s, sigma_att = options_.sigma_att_rad * s;
  if (options_.add_noise) perturb_pose(m.p_c1_c2, m.q_c1_c2, sigma_pos, sigma_att, rng_, normal_);
  m.covariance = pose_covariance(sigma_pos, sigma_att);

  const bool new_keyframe =
      !options_.keyframes_enabled ||
      static_cast<double>(image.t_ns - keyframe_.t_ns) * 1e-9 >= options_.keyframe_hold_s - 1e-9;
  if (new_keyframe) keyframe_ = image;
  m.keyframes[0] = keyframe_.seq;
  m.keyframe_count = 1;

  queue_.push(trigger.t_ns + options_.delay_ns, m);
}

}  // namespace navbox::sim
