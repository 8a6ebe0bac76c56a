#include "companion/stereo/offload/offload_sgm_backend.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <utility>

#include "companion/stereo/offload/semaphore_wait.hpp"
#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::stereo {
namespace {

using namespace offload;

/// Longest wait on a semaphore before the accelerator process is looked at again.
constexpr std::int64_t kLivenessSliceNs = 10'000'000;

bool has_size(const GreyImageView& image, int width_px, int height_px) {
  return image.data != nullptr && image.width_px == width_px && image.height_px == height_px &&
         image.stride_px >= width_px;
}

bool has_size(const DisparityX16View& image, int width_px, int height_px) {
  return image.data != nullptr && image.width_px == width_px && image.height_px == height_px &&
         image.stride_px >= width_px;
}

void copy_into_window(const GreyImageView& from, std::uint8_t* window) {
  for (int y = 0; y < from.height_px; ++y) {
    std::memcpy(window + std::size_t(y) * kWindowWidthPx, from.row(y), std::size_t(from.width_px));
  }
}

void copy_out_of_window(const std::int16_t* window, const DisparityX16View& to) {
  for (int y = 0; y < to.height_px; ++y) {
    std::memcpy(to.row(y), window + std::size_t(y) * kWindowWidthPx,
                std::size_t(to.width_px) * sizeof(std::int16_t));
  }
}

std::string fresh_region_name() {
  static std::atomic<unsigned> regions_made{0};
  return "/navbox-stereo-offload-" + std::to_string(getpid()) + "-" +
         std::to_string(regions_made++);
}

/// The region's name once the size, the options and the program are fine.
std::string checked_region_name(int width_px, int height_px, int disparities,
                                const SgmOptions& options, const std::string& accelerator_path) {
  if (const std::string error = check_window_fit(width_px, height_px); !error.empty()) {
    throw std::invalid_argument("offload backend: " + error);
  }
  if (const std::string error = check_sgm_setup(width_px, height_px, disparities, options);
      !error.empty()) {
    throw std::invalid_argument("offload backend: " + error);
  }
  if (accelerator_path.empty() || access(accelerator_path.c_str(), X_OK) != 0) {
    throw std::invalid_argument(
        "offload backend: no executable navbox-stereo-accel at '" + accelerator_path +
        "': build the navbox-stereo-accel target beside the daemon or give its path");
  }
  return fresh_region_name();
}

}  // namespace

OffloadSgmBackend::OffloadSgmBackend(int width_px, int height_px, int disparities,
                                     const SgmOptions& options, OffloadOptions offload)
    : width_px_(width_px),
      height_px_(height_px),
      options_(options),
      offload_(std::move(offload)),
      accelerator_path_(offload_.accelerator_path.empty()
                            ? program_beside_running_executable("navbox-stereo-accel")
                            : offload_.accelerator_path),
      mapping_(SharedMemoryMapping::create(
          checked_region_name(width_px, height_px, disparities, options, accelerator_path_),
          sizeof(OffloadRegion))),
      region_(
          initialise_region(mapping_.data(), width_px, height_px, disparities, options, getpid())),
      segment_filter_(width_px, height_px) {
  if (std::string failure = start_accelerator(); !failure.empty()) {
    destroy_region_semaphores(*region_);
    throw std::runtime_error("offload backend: " + failure);
  }
}

OffloadSgmBackend::~OffloadSgmBackend() {
  region_->header.host_closing.store(1, std::memory_order_release);
  accelerator_.stop(offload_.stop_grace_ms);
  destroy_region_semaphores(*region_);
}

std::string OffloadSgmBackend::start_accelerator() {
  try {
    accelerator_.start(accelerator_path_, {"--region", mapping_.name()});
  } catch (const std::exception& error) {
    return error.what();
  }
  RegionHeader& header = region_->header;
  const std::int64_t deadline_ns = monotonic_deadline_ns(offload_.start_timeout_ms * 1'000'000);
  for (;;) {
    const std::int64_t remaining_ns = deadline_ns - hal::linux_port::monotonic_now_ns();
    if (wait_semaphore(header.accelerator_ready, std::min(remaining_ns, kLivenessSliceNs)) ==
        SemaphoreWait::kPosted) {
      if (header.accelerator_state.load(std::memory_order_acquire) == AcceleratorState::kReady)
        return {};
      accelerator_.stop(offload_.stop_grace_ms);
      return "navbox-stereo-accel could not build its matcher: " +
             std::string(header.accelerator_error,
                         strnlen(header.accelerator_error, sizeof header.accelerator_error));
    }
    if (!accelerator_.running()) {
      return "navbox-stereo-accel ended (" + accelerator_.end_description() +
             ") before it was ready; its standard error says why";
    }
    if (remaining_ns <= 0) {
      accelerator_.stop(offload_.stop_grace_ms);
      return "navbox-stereo-accel was not ready within " +
             std::to_string(offload_.start_timeout_ms) + " ms";
    }
  }
}

BackendStatus OffloadSgmBackend::restart() {
  pairs_lost_ += static_cast<std::uint64_t>(in_flight_);
  in_flight_ = 0;
  accelerator_.stop(offload_.stop_grace_ms);
  reset_for_new_accelerator(*region_);
  next_submit_slot_ = 0;
  next_collect_slot_ = 0;
  start_failure_ = start_accelerator();
  down_ = !start_failure_.empty();
  if (down_) return BackendStatus::kDown;
  ++restarts_;
  return BackendStatus::kOk;
}

std::string OffloadSgmBackend::down_reason() const {
  if (!down_) return {};
  if (!start_failure_.empty()) return start_failure_;
  return "navbox-stereo-accel ended (" + accelerator_.end_description() + ")";
}

void OffloadSgmBackend::mark_down() {
  pairs_lost_ += static_cast<std::uint64_t>(in_flight_);
  in_flight_ = 0;
  down_ = true;
  start_failure_.clear();
}

bool OffloadSgmBackend::accelerator_alive() {
  if (accelerator_.running()) return true;
  mark_down();
  return false;
}

BackendStatus OffloadSgmBackend::submit(const RectifiedPair& pair) {
  if (down_ && restart() != BackendStatus::kOk) return BackendStatus::kDown;
  if (in_flight_ == kSlotCount) return BackendStatus::kBusy;
  if (!has_size(pair.left, width_px_, height_px_) || !has_size(pair.right, width_px_, height_px_)) {
    return BackendStatus::kSizeMismatch;
  }
  if (!accelerator_alive()) return BackendStatus::kDown;
  const std::int64_t submitted_ns = hal::linux_port::monotonic_now_ns();
  Slot& slot = region_->slots[next_submit_slot_];
  copy_into_window(pair.left, slot.left_window);
  copy_into_window(pair.right, slot.right_window);
  slot.control.trigger_seq = pair.trigger_seq;
  slot.control.exposure_start_ns = pair.exposure_start_ns;
  slot.control.state.store(SlotState::kSubmitted, std::memory_order_release);
  pairs_in_flight_[static_cast<std::size_t>(next_submit_slot_)] = {
      pair.trigger_seq, pair.exposure_start_ns, submitted_ns};
  sem_post(&slot.control.submitted);
  next_submit_slot_ = (next_submit_slot_ + 1) % kSlotCount;
  ++in_flight_;
  return BackendStatus::kOk;
}

BackendStatus OffloadSgmBackend::collect(std::int64_t timeout_ns, DisparityStamp& stamp,
                                         const DisparityX16View& disparity) {
  if (down_) return BackendStatus::kDown;
  if (in_flight_ == 0) return BackendStatus::kEmpty;
  if (!has_size(disparity, width_px_, height_px_)) return BackendStatus::kSizeMismatch;
  Slot& slot = region_->slots[next_collect_slot_];
  const std::int64_t deadline_ns = monotonic_deadline_ns(timeout_ns);
  for (;;) {
    const std::int64_t remaining_ns = deadline_ns - hal::linux_port::monotonic_now_ns();
    if (wait_semaphore(slot.control.matched, std::min(remaining_ns, kLivenessSliceNs)) ==
        SemaphoreWait::kPosted) {
      break;
    }
    if (!accelerator_alive()) return BackendStatus::kDown;
    if (remaining_ns <= 0) return BackendStatus::kTimeout;
  }
  const PairInFlight& expected = pairs_in_flight_[static_cast<std::size_t>(next_collect_slot_)];
  if (slot.control.state.load(std::memory_order_acquire) != SlotState::kMatched ||
      slot.control.matched_trigger_seq != expected.trigger_seq) {
    // The card answered for another pair than the host gave it: nothing in this slot can be
    // trusted.
    accelerator_.stop(offload_.stop_grace_ms);
    mark_down();
    return BackendStatus::kDown;
  }
  copy_out_of_window(slot.disparity_window_x16, disparity);
  last_card_match_ms_ = static_cast<double>(slot.control.card_match_ns) * 1e-6;
  slot.control.state.store(SlotState::kFree, std::memory_order_release);
  segment_filter_.apply(disparity, options_.segment_min_size_px,
                        options_.segment_max_step_px * kDisparityScale);
  stamp.trigger_seq = expected.trigger_seq;
  stamp.exposure_start_ns = expected.exposure_start_ns;
  stamp.match_ms = static_cast<double>(hal::linux_port::monotonic_now_ns() - expected.submitted_ns) * 1e-6;
  next_collect_slot_ = (next_collect_slot_ + 1) % kSlotCount;
  --in_flight_;
  return BackendStatus::kOk;
}

}  // namespace navbox::stereo
