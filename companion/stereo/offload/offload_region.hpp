// The shared-memory region between the stereo daemon (the host) and
// navbox-stereo-accel (the FPGA card's place, thesis Paper 3 §4.2): a header
// and two slots. Each slot holds the card's fixed 1024×508 input windows for
// the left and right image, its disparity window, the pair's trigger
// sequence and the slot's state, with two process-shared semaphores:
//
//   host fills the windows, state kSubmitted, posts `submitted` ──► card
//   card: state kMatching, matches, state kMatched, posts `matched` ──► host
//   host copies the disparity out, state kFree
//
// The pair sits in the top-left corner of each window (row stride 1024 px).
// The card's matcher is built for the used size (header) and reads only that
// area, so the padding never takes part in a match and the disparity at the
// image's right and bottom edges is the one an in-process matcher gives.
// Both sides use the slots in turn (0, 1, 0, …): pairs leave in the order
// they came in.
#pragma once

#include <semaphore.h>
#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

#include "companion/stereo/sgm/image_view.hpp"
#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo::offload {

inline constexpr int kWindowWidthPx = 1024;
inline constexpr int kWindowHeightPx = 508;
inline constexpr std::size_t kWindowPixels =
    std::size_t{kWindowWidthPx} * std::size_t{kWindowHeightPx};
inline constexpr int kSlotCount = 2;
inline constexpr std::uint64_t kRegionMagic = 0x444c464f5842564eull;  // "NVBXOFLD" little-endian
inline constexpr std::uint32_t kRegionVersion = 1;

enum class SlotState : std::uint32_t { kFree, kSubmitted, kMatching, kMatched };
enum class AcceleratorState : std::uint32_t { kStarting, kReady, kFailed };

/// The card's matcher options: SgmOptions without the small-segment filter,
/// which the host runs on the card's output.
struct CardOptions {
  std::int32_t p1 = 0;
  std::int32_t p2_base = 0;
  std::int32_t uniqueness_percent = 0;
  std::int32_t subpixel = 0;
  std::int32_t lr_max_diff_px = 0;
  std::int32_t threads = 1;
  std::int32_t simd = 0;  // SimdPath
};

struct alignas(64) SlotControl {
  std::atomic<SlotState> state{SlotState::kFree};
  /// Written by the host with the pair.
  std::uint64_t trigger_seq = 0;
  std::int64_t exposure_start_ns = 0;
  /// Written by the card with the disparity: the trigger_seq it matched.
  std::uint64_t matched_trigger_seq = 0;
  /// The card's time for census, cost, aggregation, winner-takes-all and LR check.
  std::int64_t card_match_ns = 0;
  sem_t submitted;  ///< host → card: the windows hold a new pair
  sem_t matched;    ///< card → host: the disparity window holds its disparity
};

struct alignas(64) Slot {
  SlotControl control;
  alignas(64) std::uint8_t left_window[kWindowPixels];
  alignas(64) std::uint8_t right_window[kWindowPixels];
  alignas(64) std::int16_t disparity_window_x16[kWindowPixels];
};

struct alignas(64) RegionHeader {
  std::uint64_t magic = 0;
  std::uint32_t version = 0;
  std::uint32_t region_bytes = 0;
  std::int32_t window_width_px = kWindowWidthPx;
  std::int32_t window_height_px = kWindowHeightPx;
  std::int32_t window_stride_px = kWindowWidthPx;
  std::int32_t used_width_px = 0;
  std::int32_t used_height_px = 0;
  std::int32_t disparities = 0;
  CardOptions options;
  std::int32_t host_pid = 0;
  std::atomic<std::int32_t> accelerator_pid{0};
  std::atomic<AcceleratorState> accelerator_state{AcceleratorState::kStarting};
  /// Set by the host when it closes the region; the card then exits.
  std::atomic<std::uint32_t> host_closing{0};
  sem_t accelerator_ready;  ///< card → host, once: kReady or kFailed is set
  char accelerator_error[256] = {};
};

struct OffloadRegion {
  RegionHeader header;
  Slot slots[kSlotCount];
};

static_assert(std::atomic<SlotState>::is_always_lock_free &&
                  std::atomic<std::int32_t>::is_always_lock_free,
              "the region's atomics are shared between processes and must be lock-free");
static_assert(sizeof(OffloadRegion) < (std::size_t{1} << 32), "region_bytes is 32 bit");

/// Empty if a used_width_px × used_height_px pair fits the window; otherwise
/// what is wrong and what to do.
[[nodiscard]] std::string check_window_fit(int used_width_px, int used_height_px);

/// Lays the header and the slots out in fresh memory of sizeof(OffloadRegion)
/// bytes and creates the semaphores (host, once per region).
OffloadRegion* initialise_region(void* memory, int used_width_px, int used_height_px,
                                 int disparities, const SgmOptions& options, pid_t host_pid);
/// Free slots, state kStarting and fresh semaphores for a new card process;
/// only while no card process is attached.
void reset_for_new_accelerator(OffloadRegion& region);
/// Destroys the semaphores (host, when no card process is attached any more).
void destroy_region_semaphores(OffloadRegion& region);

/// Empty if the mapped memory holds a region this build understands;
/// otherwise what is wrong (card side, before it uses the region).
[[nodiscard]] std::string check_region(const void* memory, std::size_t mapped_bytes);

[[nodiscard]] CardOptions card_options(const SgmOptions& options);
/// The card's matcher options: segment filter off.
[[nodiscard]] SgmOptions card_sgm_options(const CardOptions& options);

[[nodiscard]] inline GreyImageView window_view(const std::uint8_t* window, int width_px,
                                               int height_px) {
  return {window, width_px, height_px, kWindowWidthPx};
}
[[nodiscard]] inline DisparityX16View window_view(std::int16_t* window, int width_px,
                                                  int height_px) {
  return {window, width_px, height_px, kWindowWidthPx};
}

}  // namespace navbox::stereo::offload
