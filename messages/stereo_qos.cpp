#include "messages/stereo_qos.hpp"

#include "messages/topics.hpp"

namespace navbox::link {

const char* topic_name(StereoTopic t) {
  switch (t) {
    case StereoTopic::kLeftRect:
      return topic::kStereoLeftRect;
    case StereoTopic::kDisparity:
      return topic::kStereoDisparity;
    case StereoTopic::kDepth:
      return topic::kStereoDepth;
  }
  return topic::kStereoDisparity;
}

std::int32_t history_depth(StereoTopic t) { return t == StereoTopic::kDepth ? 1 : 2; }

namespace {

QosPtr stereo_qos(const LinkQosOptions& o, std::int32_t depth) {
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, o.liveliness_lease_ns);
  return q;
}

}  // namespace

QosPtr stereo_writer_qos(StereoTopic t, const LinkQosOptions& o) {
  return stereo_qos(o, history_depth(t));
}

QosPtr stereo_reader_qos(StereoTopic t, const LinkQosOptions& o,
                         std::int32_t reader_history_depth) {
  return stereo_qos(o, reader_history_depth > 0 ? reader_history_depth : history_depth(t));
}

}  // namespace navbox::link
