// The DDS side of navbox-rt: used only by its non-RT link thread (dds_write
// allocates inside Cyclone). poll_once() publishes what the RT threads left
// in the out-rings (state, triggers, health, simulated camera poses) and moves
// validated delta poses and PRF observations from DDS into the filter's
// in-rings. Hostile samples are rejected and counted (sample_validation.hpp);
// a full in-ring is a counted drop, never a wait. It watches the companion's
// writers: liveliness (a killed VO process is noticed after about one lease,
// QOS.md) and the delta-pose deadline.
//
//   DdsLink link(options, rings);
//   if (auto s = link.open(); !s) { report(s, link.error_detail()); }
//   while (running) { link.wait_for_input(2'000'000); link.poll_once(clock.now_ns()); }
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hal/interfaces/status.hpp"
#include "messages/dds_participant.hpp"
#include "messages/link_qos.hpp"
#include "rt_core/link/link_rings.hpp"
#include "messages/msg_conversions.hpp"
#include "messages/sample_validation.hpp"

namespace navbox::link {

struct DdsLinkOptions {
  std::uint32_t domain_id = 0;
  std::string config_xml;  ///< empty: CYCLONEDDS_URI or Cyclone's defaults
  LinkQosOptions qos{};
  SampleValidationOptions validation{};
  std::size_t max_items_per_poll = 256;  ///< per ring and per reader in one poll_once()
};

struct DdsLinkCounters {
  std::uint64_t state_published = 0;
  std::uint64_t triggers_published = 0;
  std::uint64_t health_published = 0;
  std::uint64_t sim_camera_poses_published = 0;
  std::uint64_t write_failures = 0;

  std::uint64_t delta_poses_received = 0;  ///< valid samples taken from DDS
  std::uint64_t delta_poses_accepted = 0;  ///< pushed into the in-ring
  std::uint64_t delta_pose_ring_drops = 0;
  std::uint64_t prf_received = 0;
  std::uint64_t prf_accepted = 0;
  std::uint64_t prf_ring_drops = 0;
  std::uint64_t take_failures = 0;
  LinkRejectionCounters rejections{};

  std::uint64_t delta_pose_deadline_misses = 0;  ///< requested deadline missed, total
  std::uint64_t incompatible_qos = 0;            ///< writers that could not match our readers
  std::uint64_t samples_lost = 0;                ///< reliable samples the writer gave up on
};

/// The companion's writers of delta poses and PRF observations.
struct CompanionLiveliness {
  bool alive = false;               ///< at least one companion writer alive
  std::uint32_t alive_writers = 0;  ///< delta-pose + PRF writers alive
  std::uint64_t losses = 0;         ///< alive -> lost transitions
  std::int64_t lost_at_ns = 0;      ///< now_ns of the poll that saw the last loss (0: never)
  std::int64_t alive_since_ns = 0;  ///< now_ns of the poll that saw the last (re)gain
};

class DdsLink {
 public:
  static constexpr std::size_t kTakeBatch = 16;  ///< samples per dds_take

  DdsLink(const DdsLinkOptions& options, const LinkRings& rings);
  DdsLink(const DdsLink&) = delete;
  DdsLink& operator=(const DdsLink&) = delete;
  ~DdsLink() { close(); }

  /// Participant, topics, writers, readers, waitset. Start-up only. On
  /// failure nothing stays open (error_detail() says why).
  hal::Status open();
  /// Deletes every entity (writers first: readers elsewhere see them go).
  void close();
  [[nodiscard]] bool is_open() const { return participant_.get() > 0; }
  [[nodiscard]] const char* error_detail() const { return participant_.error_detail(); }

  /// Block (link thread only) until a DDS sample or a liveliness/deadline
  /// event arrives, or timeout_ns passes. Returns false on timeout.
  bool wait_for_input(std::int64_t timeout_ns);

  /// One pass: out-rings → DDS writers, DDS readers → validation → in-rings,
  /// status updates. now_ns: the shared monotonic clock.
  void poll_once(std::int64_t now_ns);

  /// Readers matched by our writer of topic t (state, trigger, health,
  /// sim camera pose); 0 for the topics we read or a writer we do not have.
  [[nodiscard]] std::uint32_t matched_readers(LinkTopic t) const;

  [[nodiscard]] const DdsLinkCounters& counters() const { return counters_; }
  [[nodiscard]] const CompanionLiveliness& companion() const { return companion_; }
  [[nodiscard]] const DdsLinkOptions& options() const { return options_; }

 private:
  void publish_out_rings();
  void take_delta_poses();
  void take_prf_observations();
  void update_status(std::int64_t now_ns);
  hal::Status open_entities();
  void write(dds_entity_t writer, const void* sample, std::uint64_t& published);

  DdsLinkOptions options_;
  LinkRings rings_;
  DdsLinkCounters counters_{};
  CompanionLiveliness companion_{};

  DdsParticipant participant_;  // declared first: destroyed last
  DdsEntity state_writer_, trigger_writer_, health_writer_, sim_camera_pose_writer_;
  DdsEntity delta_pose_reader_, prf_reader_;
  DdsEntity waitset_;

  // Fixed take buffers (no sequences in these types: dds_take copies into them).
  std::array<DeltaPoseMsg, kTakeBatch> delta_buf_{};
  std::array<PrfObservationMsg, kTakeBatch> prf_buf_{};
  std::array<void*, kTakeBatch> delta_ptrs_{};
  std::array<void*, kTakeBatch> prf_ptrs_{};
  std::array<dds_sample_info_t, kTakeBatch> infos_{};
};

}  // namespace navbox::link
