// The DDS shell of `navbox-vo --source sim`: readers of rt/navbox/trigger and
// rt/navbox/sim_camera_pose, the writer of rt/navbox/delta_pose (liveliness
// AUTOMATIC with the link's short lease, so navbox-rt notices a dead VO), and
// the loop that pairs, runs the simulated VO on the real clock and publishes.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "companion/vo/sim_vo_source.hpp"
#include "companion/vo/trigger_pose_pairing.hpp"
#include "companion/vo/vo_options.hpp"
#include "hal/interfaces/status.hpp"
#include "messages/dds_participant.hpp"
#include "messages/msg_conversions.hpp"

namespace navbox::vo {

class SimVoDaemon {
 public:
  static constexpr std::size_t kTakeBatch = 16;

  explicit SimVoDaemon(const VoOptions& options);

  hal::Status open();
  [[nodiscard]] const char* error_detail() const { return participant_.error_detail(); }

  /// Runs until stop becomes true. Returns 0 on a clean stop.
  int run(const std::atomic<bool>& stop);

 private:
  void take_triggers();
  void take_poses();
  void publish_ready(std::int64_t now_ns);
  void print_stats(std::int64_t now_ns, bool final_line);

  VoOptions options_;
  SimVoSource source_;
  TriggerPosePairing pairing_;

  link::DdsParticipant participant_;
  link::DdsEntity trigger_reader_, pose_reader_, delta_writer_, waitset_;

  std::array<link::TriggerEventMsg, kTakeBatch> trigger_buf_{};
  std::array<link::SimCameraPoseMsg, kTakeBatch> pose_buf_{};
  std::array<void*, kTakeBatch> trigger_ptrs_{}, pose_ptrs_{};
  std::array<dds_sample_info_t, kTakeBatch> infos_{};

  std::uint64_t triggers_ = 0, poses_ = 0, published_ = 0, write_failures_ = 0;
  std::uint64_t triggers_at_last_stats_ = 0;
  std::int64_t start_ns_ = 0, last_stats_ns_ = 0;
};

}  // namespace navbox::vo
