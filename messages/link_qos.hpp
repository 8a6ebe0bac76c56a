// QoS of every navbox topic, for both ends (QOS.md says why). One function
// per end so that writer and reader always agree: a writer offering less
// than its reader requests would not match, and the mismatch is counted as
// incompatible QoS. Start-up only (dds_create_qos allocates).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>

namespace navbox::link {

enum class LinkTopic : std::uint8_t {
  kState,
  kTrigger,
  kHealth,
  kSimCameraPose,
  kDeltaPose,
  kPrfObservation,
};

struct LinkQosOptions {
  /// Liveliness AUTOMATIC lease of every writer; readers request the same.
  /// A killed process is noticed after about this long.
  std::int64_t liveliness_lease_ns = 200'000'000;
  /// Delta poses arrive once per trigger (~10 Hz); a silence longer than this
  /// is a counted deadline miss on the RT side.
  std::int64_t delta_pose_deadline_ns = 500'000'000;
};

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// History depth of a topic (1 for the best-effort state).
std::int32_t history_depth(LinkTopic t);
bool is_reliable(LinkTopic t);

QosPtr writer_qos(LinkTopic t, const LinkQosOptions& o);
QosPtr reader_qos(LinkTopic t, const LinkQosOptions& o);

}  // namespace navbox::link
