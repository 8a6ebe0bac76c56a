// The image vocabulary of the cameras: the pixel layout a camera streams and
// one frame as a camera delivers it — a view of pixels in one of the
// camera's fixed buffers, tagged with its trigger sequence, exposure start
// and duration, and gain.
#pragma once

#include <cstdint>
#include <span>

namespace navbox::hal {

enum class PixelFormat : std::uint8_t {
  kGrey8,  ///< 8-bit luminance, one byte per pixel (V4L2 GREY)
};

[[nodiscard]] constexpr const char* describe(PixelFormat f) {
  switch (f) {
    case PixelFormat::kGrey8: return "GREY (8-bit grey)";
  }
  return "unknown";
}

[[nodiscard]] constexpr std::uint32_t bytes_per_pixel(PixelFormat f) {
  switch (f) {
    case PixelFormat::kGrey8: return 1;
  }
  return 0;
}

struct ImageFormat {
  std::uint32_t width_px = 0;
  std::uint32_t height_px = 0;
  PixelFormat pixel = PixelFormat::kGrey8;
  std::uint32_t stride_bytes = 0;  ///< bytes from one row to the next (>= width * bytes per pixel)

  [[nodiscard]] constexpr std::uint32_t image_bytes() const { return stride_bytes * height_px; }
  constexpr bool operator==(const ImageFormat&) const = default;
};

/// The MT9V034 global-shutter sensor of the stereo pair: 752 x 480, 8-bit grey.
inline constexpr ImageFormat kMt9v034Grey{752, 480, PixelFormat::kGrey8, 752};

/// Exposure and gain of a camera, as set and as applied to a frame.
struct ExposureSettings {
  std::int64_t exposure_ns = 0;  ///< integration time
  /// Analog gain in the device's own steps (V4L2_CID_GAIN; MT9V034: 16 = 1x,
  /// 64 = 4x).
  std::int32_t gain_steps = 0;
  constexpr bool operator==(const ExposureSettings&) const = default;
};

struct FrameInfo {
  /// Frame count of the camera since streaming started, in the order of the
  /// triggers: on two cameras of one trigger line the frames of one trigger
  /// carry the same value. Gaps mean frames the camera dropped.
  std::uint64_t trigger_seq = 0;
  std::int64_t exposure_start_ns = 0;  ///< start of integration, CLOCK_MONOTONIC [ns]
  ExposureSettings exposure{};         ///< integration time and gain of this frame
  std::uint32_t frames_dropped_before = 0;  ///< sequence gap just before this frame
};

/// A frame on loan from the camera: `pixels` points into one of its buffers
/// and stays valid until the frame is given back with Camera::release().
struct ImageFrame {
  FrameInfo info{};
  ImageFormat format{};
  std::span<const std::uint8_t> pixels{};
  std::uint32_t buffer_index = 0;  ///< the camera's buffer holding the pixels

  [[nodiscard]] const std::uint8_t* row(std::uint32_t y) const {
    return pixels.data() + std::size_t{y} * format.stride_bytes;
  }
};

}  // namespace navbox::hal
