// QoS of the stereo daemon's image topics (QOS.md "Stereo images" says why):
// best effort, keep last 2 (left_rect, disparity) or 1 (depth), volatile,
// the link's liveliness lease. One function per end so that both agree.
// Start-up only (dds_create_qos allocates).
#pragma once

#include <cstdint>

#include "messages/link_qos.hpp"

namespace navbox::link {

enum class StereoTopic : std::uint8_t {
  kLeftRect,   ///< rt/navbox/stereo/left_rect, StereoImage_ mono8
  kDisparity,  ///< rt/navbox/stereo/disparity, DisparityImage_ 16SC1
  kDepth,      ///< rt/navbox/stereo/depth, StereoImage_ 32FC1
};

/// The topic's name (topics.hpp).
[[nodiscard]] const char* topic_name(StereoTopic t);
/// Keep-last depth of the writer and of a reader that asks for no other.
[[nodiscard]] std::int32_t history_depth(StereoTopic t);

QosPtr stereo_writer_qos(StereoTopic t, const LinkQosOptions& o);
/// reader_history_depth <= 0: history_depth(t). A reader may keep more
/// (history is not part of the writer-reader match), e.g. to see every frame
/// of a short run.
QosPtr stereo_reader_qos(StereoTopic t, const LinkQosOptions& o,
                         std::int32_t reader_history_depth = 0);

}  // namespace navbox::link
