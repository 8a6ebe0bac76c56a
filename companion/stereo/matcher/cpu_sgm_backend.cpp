#include "companion/stereo/matcher/cpu_sgm_backend.hpp"

#include <cstring>

namespace navbox::stereo {

namespace {

bool has_size(const GreyImageView& image, int width_px, int height_px) {
  return image.data != nullptr && image.width_px == width_px && image.height_px == height_px &&
         image.stride_px >= width_px;
}

void copy_rows(const GreyImageView& from, std::vector<std::uint8_t>& to) {
  for (int y = 0; y < from.height_px; ++y) {
    std::memcpy(to.data() + std::size_t(y) * std::size_t(from.width_px), from.row(y), std::size_t(from.width_px));
  }
}

}  // namespace

CpuSgmBackend::CpuSgmBackend(int width_px, int height_px, int disparities, const SgmOptions& options)
    : matcher_(width_px, height_px, disparities, options),
      left_(std::size_t(width_px) * std::size_t(height_px)),
      right_(std::size_t(width_px) * std::size_t(height_px)) {}

BackendStatus CpuSgmBackend::submit(const RectifiedPair& pair) {
  if (pending_) return BackendStatus::kBusy;
  if (!has_size(pair.left, matcher_.width_px(), matcher_.height_px()) ||
      !has_size(pair.right, matcher_.width_px(), matcher_.height_px())) {
    return BackendStatus::kSizeMismatch;
  }
  copy_rows(pair.left, left_);
  copy_rows(pair.right, right_);
  stamp_ = {pair.trigger_seq, pair.exposure_start_ns, 0.0};
  submitted_ = std::chrono::steady_clock::now();
  pending_ = true;
  return BackendStatus::kOk;
}

BackendStatus CpuSgmBackend::collect(std::int64_t /*timeout_ns*/, DisparityStamp& stamp,
                                     const DisparityX16View& disparity) {
  if (!pending_) return BackendStatus::kEmpty;
  const int w = matcher_.width_px(), h = matcher_.height_px();
  const GreyImageView left{left_.data(), w, h, w};
  const GreyImageView right{right_.data(), w, h, w};
  if (matcher_.match(left, right, disparity) != MatchStatus::kOk) return BackendStatus::kSizeMismatch;
  pending_ = false;
  stamp = stamp_;
  stamp.match_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted_).count();
  return BackendStatus::kOk;
}

const char* describe(BackendStatus status) {
  switch (status) {
    case BackendStatus::kOk: return "ok";
    case BackendStatus::kBusy: return "every pipeline slot is in flight: collect a disparity first";
    case BackendStatus::kEmpty: return "no pair in flight to collect";
    case BackendStatus::kTimeout: return "the oldest pair is not matched yet";
    case BackendStatus::kSizeMismatch: return "an image does not have the size the backend was built for";
    case BackendStatus::kDown: return "the disparity backend is gone (accelerator process died): pairs in flight are lost";
  }
  return "unknown backend status";
}

}  // namespace navbox::stereo
