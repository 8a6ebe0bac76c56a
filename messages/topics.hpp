// Topic names of the navbox DDS link, spelled the way ROS 2's Cyclone RMW
// spells them ("rt/" prefix, type navbox::msg::dds_::X_), so a ROS 2 machine
// can subscribe later without a bridge.
#pragma once

namespace navbox::link::topic {

inline constexpr const char* kState = "rt/navbox/state";
inline constexpr const char* kTrigger = "rt/navbox/trigger";
inline constexpr const char* kHealth = "rt/navbox/health";
inline constexpr const char* kSimCameraPose = "rt/navbox/sim_camera_pose";  ///< pc-sim only
inline constexpr const char* kDeltaPose = "rt/navbox/delta_pose";
inline constexpr const char* kPrfObservation = "rt/navbox/prf_observation";
/// navbox-stereo run: the rectified left image and its disparity at the
/// camera rate, depth for the mapper every Nth frame (QOS.md "Stereo images").
inline constexpr const char* kStereoLeftRect = "rt/navbox/stereo/left_rect";
inline constexpr const char* kStereoDisparity = "rt/navbox/stereo/disparity";
inline constexpr const char* kStereoDepth = "rt/navbox/stereo/depth";

}  // namespace navbox::link::topic
