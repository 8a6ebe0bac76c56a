// Simulated keyframe stereo odometry (Paper 3 §5.1: "Stereo odometry is
// simulated as a virtual delta pose sensor. The key frame system was
// simulated to hold one key frame for one second.").
//
// Fed with every trigger of its camera line and the true body state at the
// trigger instant, it produces at trigger k the pose of camera C2 (image k) in
// camera C1 (the current keyframe image):
//   keyframes on : C1 = keyframe. The first trigger at least keyframe_hold_s
//                  after the keyframe becomes the new keyframe; its
//                  measurement goes from the old keyframe to it and lists
//                  keyframes = {k}. Otherwise keyframes = {keyframe}.
//   keyframes off: C1 = image k-1, keyframes = {k} (frame-to-frame odometry,
//                  Paper 4 §4).
// The first trigger only sets the first keyframe (no measurement).
// Noise (pose_noise.hpp): p̃ = p + n_p, C̃ = Exp(n_att) C in C1, with
// σ_pos = sigma_pos_m · s(t_k), σ_att = sigma_att_rad · s(t_k) (s from
// VisionNoiseFactor, or 1); the covariance field is that diagonal.
// Released delay_ns after the trigger: poll(t) returns the measurements whose
// release time is ≤ t, oldest first.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "sim/world/camera_geometry.hpp"
#include "sim/world/release_queue.hpp"
#include "sim/world/truth_state.hpp"
#include "sim/world/unit_normal.hpp"
#include "sim/world/vision_noise_factor.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

struct KeyframeVoOptions {
  std::uint32_t sensor_id = 0;
  double sigma_pos_m = 0.01;    ///< Paper 3 §5.1 base σ_pos
  double sigma_att_rad = 0.02;  ///< Paper 3 §5.1 base σ_att
  bool noise_factor_enabled = true;
  VisionNoiseFactorOptions noise_factor{};
  bool add_noise = true;  ///< false: exact deltas (covariance still declared)
  bool keyframes_enabled = true;
  double keyframe_hold_s = 1.0;
  std::int64_t delay_ns = 100'000'000;
  estimation::CameraExtrinsics extrinsics = default_camera_extrinsics();

  /// Paper 3 §5.1 (the defaults).
  static KeyframeVoOptions paper3() { return {}; }
  /// Paper 4 Table 1: σ 1e-3 m and 0.5°, constant; frame-to-frame (§4).
  static KeyframeVoOptions paper4_table1();
};

class KeyframeVoSensor {
 public:
  static constexpr std::size_t kQueueCapacity = 64;

  KeyframeVoSensor(const KeyframeVoOptions& options, std::uint64_t seed);

  /// Every trigger of the camera line, with the true body state at its instant.
  void on_trigger(const estimation::TriggerEvent& trigger, const TruthState& body_at_trigger);

  /// Oldest measurement released by t_ns, if any.
  std::optional<estimation::DeltaPose> poll(std::int64_t t_ns) { return queue_.pop_ready(t_ns); }

  /// s(t) applied to the base σ (1 when the factor is disabled).
  double noise_factor(std::int64_t t_ns) const;
  const VisionNoiseFactor& noise_factor_profile() const { return factor_; }

  /// Current keyframe's trigger sequence number (0 before the first trigger).
  std::uint64_t keyframe_seq() const { return keyframe_.seq; }
  std::size_t pending() const { return queue_.size(); }
  std::uint64_t dropped() const { return queue_.dropped(); }
  const KeyframeVoOptions& options() const { return options_; }

 private:
  struct Image {
    std::uint64_t seq = 0;
    std::int64_t t_ns = 0;
    CameraPose pose;
  };

  KeyframeVoOptions options_;
  VisionNoiseFactor factor_;
  std::mt19937_64 rng_;
  UnitNormal normal_;
  Image keyframe_;  // keyframes on: the keyframe; off: the previous image
  std::uint32_t line_ = 0;
  ReleaseQueue<estimation::DeltaPose, kQueueCapacity> queue_;
};

}  // namespace navbox::sim
