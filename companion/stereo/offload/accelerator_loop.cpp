#include "companion/stereo/offload/accelerator_loop.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "companion/stereo/offload/semaphore_wait.hpp"
#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::stereo::offload {

AcceleratorLoop::AcceleratorLoop(OffloadRegion& region,
                                 const volatile std::sig_atomic_t& stop_requested)
    : region_(region),
      stop_requested_(stop_requested),
      host_pid_(static_cast<pid_t>(region.header.host_pid)),
      parent_at_start_(getppid()),
      matcher_(region.header.used_width_px, region.header.used_height_px, region.header.disparities,
               card_sgm_options(region.header.options)) {}

bool AcceleratorLoop::host_present() const {
  // Spawned by the host: the host is gone once this process has a new parent.
  if (parent_at_start_ == host_pid_) return getppid() == host_pid_;
  return kill(host_pid_, 0) == 0 || errno == EPERM;
}

LoopEnd AcceleratorLoop::run(std::int64_t host_check_ms) {
  const std::int64_t host_check_ns = host_check_ms * 1'000'000;
  for (int slot_index = 0;; slot_index = (slot_index + 1) % kSlotCount) {
    Slot& slot = region_.slots[slot_index];
    for (;;) {
      if (stop_requested_ != 0) return LoopEnd::kStopRequested;
      if (region_.header.host_closing.load(std::memory_order_acquire) != 0)
        return LoopEnd::kHostClosing;
      if (wait_semaphore(slot.control.submitted, host_check_ns) == SemaphoreWait::kPosted) break;
      if (!host_present()) return LoopEnd::kHostGone;
    }
    match_slot(slot);
  }
}

void AcceleratorLoop::match_slot(Slot& slot) {
  SlotControl& control = slot.control;
  control.state.store(SlotState::kMatching, std::memory_order_relaxed);
  const int w = matcher_.width_px();
  const int h = matcher_.height_px();
  const std::int64_t start_ns = hal::linux_port::monotonic_now_ns();
  // Views of the used top-left area only: the padding of the window never takes part.
  matcher_.match(window_view(slot.left_window, w, h), window_view(slot.right_window, w, h),
                 window_view(slot.disparity_window_x16, w, h));
  control.card_match_ns = hal::linux_port::monotonic_now_ns() - start_ns;
  control.matched_trigger_seq = control.trigger_seq;
  control.state.store(SlotState::kMatched, std::memory_order_release);
  ++pairs_matched_;
  sem_post(&control.matched);
}

}  // namespace navbox::stereo::offload
