#include "companion/stereo/offload/offload_region.hpp"

#include <cstring>
#include <new>
#include <stdexcept>
#include <system_error>

namespace navbox::stereo::offload {
namespace {

void init_semaphore(sem_t& semaphore) {
  if (sem_init(&semaphore, /*pshared=*/1, 0) != 0) {
    throw std::system_error(errno, std::generic_category(), "sem_init of the offload region");
  }
}

void init_semaphores(OffloadRegion& region) {
  init_semaphore(region.header.accelerator_ready);
  for (Slot& slot : region.slots) {
    init_semaphore(slot.control.submitted);
    init_semaphore(slot.control.matched);
  }
}

}  // namespace

std::string check_window_fit(int used_width_px, int used_height_px) {
  if (used_width_px <= kWindowWidthPx && used_height_px <= kWindowHeightPx) return {};
  return "a " + std::to_string(used_width_px) + "x" + std::to_string(used_height_px) +
         " px pair does not fit the accelerator's " + std::to_string(kWindowWidthPx) + "x" +
         std::to_string(kWindowHeightPx) +
         " px input window: crop or scale the rectified images to at most " +
         std::to_string(kWindowWidthPx) + "x" + std::to_string(kWindowHeightPx) +
         " px, or use the cpu backend";
}

OffloadRegion* initialise_region(void* memory, int used_width_px, int used_height_px,
                                 int disparities, const SgmOptions& options, pid_t host_pid) {
  auto* region = new (memory) OffloadRegion;
  RegionHeader& h = region->header;
  h.magic = kRegionMagic;
  h.version = kRegionVersion;
  h.region_bytes = static_cast<std::uint32_t>(sizeof(OffloadRegion));
  h.used_width_px = used_width_px;
  h.used_height_px = used_height_px;
  h.disparities = disparities;
  h.options = card_options(options);
  h.host_pid = static_cast<std::int32_t>(host_pid);
  init_semaphores(*region);
  return region;
}

void reset_for_new_accelerator(OffloadRegion& region) {
  destroy_region_semaphores(region);
  RegionHeader& h = region.header;
  h.accelerator_pid.store(0);
  h.accelerator_state.store(AcceleratorState::kStarting);
  h.host_closing.store(0);
  std::memset(h.accelerator_error, 0, sizeof h.accelerator_error);
  for (Slot& slot : region.slots) slot.control.state.store(SlotState::kFree);
  init_semaphores(region);
}

void destroy_region_semaphores(OffloadRegion& region) {
  sem_destroy(&region.header.accelerator_ready);
  for (Slot& slot : region.slots) {
    sem_destroy(&slot.control.submitted);
    sem_destroy(&slot.control.matched);
  }
}

std::string check_region(const void* memory, std::size_t mapped_bytes) {
  if (mapped_bytes < sizeof(RegionHeader))
    return "the shared-memory region is smaller than its header";
  const auto& h = static_cast<const OffloadRegion*>(memory)->header;
  if (h.magic != kRegionMagic)
    return "the shared-memory region is not a stereo offload region (wrong magic)";
  if (h.version != kRegionVersion || h.region_bytes != sizeof(OffloadRegion) ||
      mapped_bytes < sizeof(OffloadRegion)) {
    return "the shared-memory region has layout version " + std::to_string(h.version) + " and " +
           std::to_string(h.region_bytes) + " bytes; this navbox-stereo-accel expects version " +
           std::to_string(kRegionVersion) + " and " + std::to_string(sizeof(OffloadRegion)) +
           " bytes: run the navbox-stereo-accel built with the stereo daemon";
  }
  if (h.window_width_px != kWindowWidthPx || h.window_height_px != kWindowHeightPx ||
      h.window_stride_px != kWindowWidthPx) {
    return "the region's input window is not " + std::to_string(kWindowWidthPx) + "x" +
           std::to_string(kWindowHeightPx) + " px";
  }
  if (h.used_width_px <= 0 || h.used_height_px <= 0) return "the region names no image size";
  if (h.options.simd < static_cast<std::int32_t>(SimdPath::kAuto) ||
      h.options.simd > static_cast<std::int32_t>(SimdPath::kNeon)) {
    return "the region names an unknown SIMD path";
  }
  return check_window_fit(h.used_width_px, h.used_height_px);
}

CardOptions card_options(const SgmOptions& options) {
  return {options.p1,
          options.p2_base,
          options.uniqueness_percent,
          options.subpixel ? 1 : 0,
          options.lr_max_diff_px,
          options.threads,
          static_cast<std::int32_t>(options.simd)};
}

SgmOptions card_sgm_options(const CardOptions& options) {
  SgmOptions sgm;
  sgm.p1 = options.p1;
  sgm.p2_base = options.p2_base;
  sgm.uniqueness_percent = options.uniqueness_percent;
  sgm.subpixel = options.subpixel != 0;
  sgm.lr_max_diff_px = options.lr_max_diff_px;
  sgm.segment_min_size_px = 0;
  sgm.threads = options.threads;
  sgm.simd = static_cast<SimdPath>(options.simd);
  return sgm;
}

}  // namespace navbox::stereo::offload
