// The offload backend of the FPGA-host boundary (thesis Paper 3 §4.2): the
// matcher runs in navbox-stereo-accel, the FPGA card's place, fed through a
// shared-memory region with two slots (offload_region.hpp). Two pairs are in
// flight: while the card matches pair n+1 the host collects pair n and runs
// the small-segment filter on it. Disparities equal CpuSgmBackend's with the
// same options bit for bit.
//
//   OffloadSgmBackend backend(752, 480, 128, {.threads = 2});
//   backend.submit(pair_0); backend.submit(pair_1);
//   backend.collect(timeout_ns, stamp, disparity);   // pair_0's, then submit pair_2 …
//
// When the accelerator process dies, submit() and collect() return kDown
// and the pairs in flight are counted in pairs_lost(); the next submit()
// starts a fresh accelerator (restart() does it at once). Waits are bounded:
// the process is looked at every few milliseconds of a wait.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdint>
#include <string>

#include "companion/stereo/matcher/disparity_backend.hpp"
#include "companion/stereo/offload/accelerator_process.hpp"
#include "companion/stereo/offload/offload_region.hpp"
#include "companion/stereo/offload/shared_memory_mapping.hpp"
#include "companion/stereo/sgm/segment_filter.hpp"
#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

struct OffloadOptions {
  /// navbox-stereo-accel; empty: the one in the folder of the running executable.
  std::string accelerator_path;
  /// How long the accelerator may take to attach and build its matcher.
  std::int64_t start_timeout_ms = 10'000;
  /// How long the accelerator may take to exit after SIGTERM before SIGKILL.
  std::int64_t stop_grace_ms = 2'000;
};

class OffloadSgmBackend final : public DisparityBackend {
 public:
  /// Creates the region and starts the accelerator. Throws
  /// std::invalid_argument for a pair larger than the 1024×508 window,
  /// options the matcher refuses or no accelerator program, and
  /// std::runtime_error when the accelerator does not start.
  OffloadSgmBackend(int width_px, int height_px, int disparities, const SgmOptions& options,
                    OffloadOptions offload = {});
  /// Stops the accelerator (SIGTERM, then SIGKILL) and removes the region.
  ~OffloadSgmBackend() override;
  OffloadSgmBackend(const OffloadSgmBackend&) = delete;
  OffloadSgmBackend& operator=(const OffloadSgmBackend&) = delete;

  BackendStatus submit(const RectifiedPair& pair) override;
  BackendStatus collect(std::int64_t timeout_ns, DisparityStamp& stamp,
                        const DisparityX16View& disparity) override;
  [[nodiscard]] int pipeline_depth() const override { return offload::kSlotCount; }
  [[nodiscard]] int in_flight() const override { return in_flight_; }
  [[nodiscard]] const char* name() const override { return "offload"; }

  /// Stops the accelerator if it runs (pairs in flight are lost), starts a
  /// fresh one on the same region: kOk when it is ready, else kDown
  /// (down_reason() says why).
  BackendStatus restart();

  /// Pairs submitted whose disparity never came back because the accelerator died or was restarted.
  [[nodiscard]] std::uint64_t pairs_lost() const { return pairs_lost_; }
  /// Accelerators started after the first.
  [[nodiscard]] std::uint64_t restarts() const { return restarts_; }
  [[nodiscard]] bool down() const { return down_; }
  /// Why the backend is down, in words ("" while it is up).
  [[nodiscard]] std::string down_reason() const;
  /// The accelerator's process id (-1 while none runs).
  [[nodiscard]] pid_t accelerator_pid() const { return accelerator_.pid(); }
  [[nodiscard]] const std::string& accelerator_path() const { return accelerator_path_; }
  /// The shared-memory object's name (under /dev/shm without the slash).
  [[nodiscard]] const std::string& region_name() const { return mapping_.name(); }
  /// The card's own time for the last collected pair (no queueing, no segment filter).
  [[nodiscard]] double last_card_match_ms() const { return last_card_match_ms_; }

 private:
  struct PairInFlight {
    std::uint64_t trigger_seq = 0;
    std::int64_t exposure_start_ns = 0;
    std::int64_t submitted_ns = 0;
  };

  /// Spawns the accelerator and waits for it to report; "" or why it did not start.
  std::string start_accelerator();
  /// False when the accelerator has ended: the backend is down, the pairs in flight lost.
  bool accelerator_alive();
  void mark_down();

  int width_px_;
  int height_px_;
  SgmOptions options_;
  OffloadOptions offload_;
  std::string accelerator_path_;
  offload::SharedMemoryMapping mapping_;
  offload::OffloadRegion* region_;
  offload::AcceleratorProcess accelerator_;
  SegmentFilter segment_filter_;
  std::array<PairInFlight, offload::kSlotCount> pairs_in_flight_{};
  int next_submit_slot_ = 0;
  int next_collect_slot_ = 0;
  int in_flight_ = 0;
  bool down_ = false;
  std::string start_failure_;
  std::uint64_t pairs_lost_ = 0;
  std::uint64_t restarts_ = 0;
  double last_card_match_ms_ = 0.0;
};

}  // namespace navbox::stereo
