// The simulated VO of `navbox-vo --source sim`: the keyframe delta-pose
// sensor of the simulated world (sim/world/keyframe_vo_sensor.hpp) fed
// with trigger/pose pairs received over DDS instead of an in-process truth.
// The truth topic already carries the camera pose, so the sensor runs with
// identity extrinsics on a "body" that is the camera: its delta poses are
// exactly those between the camera poses at the two triggers, with the
// sensor's noise and covariance. Measurements come out delay_ns after their
// trigger, in the shared monotonic time base.
#pragma once

#include <cstdint>
#include <optional>

#include "companion/vo/trigger_pose_pairing.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"

namespace navbox::vo {

class SimVoSource {
 public:
  SimVoSource(const sim::KeyframeVoOptions& options, std::uint64_t seed, std::uint32_t line);

  /// False (and counted) if the pair is for another line or holds a
  /// non-finite or non-unit pose.
  bool on_pair(const TriggerPosePair& pair);
  /// The oldest measurement whose release time is <= now_ns.
  std::optional<estimation::DeltaPose> poll(std::int64_t now_ns) { return sensor_.poll(now_ns); }

  [[nodiscard]] std::uint64_t rejected_poses() const { return rejected_poses_; }
  [[nodiscard]] std::uint64_t other_line() const { return other_line_; }
  [[nodiscard]] std::uint64_t images() const { return images_; }
  [[nodiscard]] const sim::KeyframeVoSensor& sensor() const { return sensor_; }

  static sim::KeyframeVoOptions with_identity_extrinsics(sim::KeyframeVoOptions o);

 private:
  sim::KeyframeVoSensor sensor_;
  std::uint32_t line_;
  std::uint64_t rejected_poses_ = 0, other_line_ = 0, images_ = 0;
};

}  // namespace navbox::vo
