#include "messages/link_qos.hpp"

namespace navbox::link {

std::int32_t history_depth(LinkTopic t) {
  switch (t) {
    case LinkTopic::kState:
      return 1;
    case LinkTopic::kHealth:
      return 4;
    case LinkTopic::kTrigger:
    case LinkTopic::kSimCameraPose:
    case LinkTopic::kDeltaPose:
    case LinkTopic::kPrfObservation:
      return 32;
  }
  return 1;
}

bool is_reliable(LinkTopic t) { return t != LinkTopic::kState; }

namespace {

QosPtr common_qos(LinkTopic t, const LinkQosOptions& o) {
  QosPtr q(dds_create_qos());
  if (is_reliable(t)) {
    // A writer with keep-last history never waits for slow readers; the
    // blocking time only bounds resource-limit waits of the (non-RT) link thread.
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(5));
  } else {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, history_depth(t));
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, o.liveliness_lease_ns);
  if (t == LinkTopic::kDeltaPose) dds_qset_deadline(q.get(), o.delta_pose_deadline_ns);
  return q;
}

}  // namespace

QosPtr writer_qos(LinkTopic t, const LinkQosOptions& o) { return common_qos(t, o); }

QosPtr reader_qos(LinkTopic t, const LinkQosOptions& o) { return common_qos(t, o); }

}  // namespace navbox::link
