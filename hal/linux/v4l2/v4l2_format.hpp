// Format negotiation of a V4L2 capture device: the VIDIOC_S_FMT request for
// the format the stereo pair needs (GREY 752x480 for the MT9V034), the check
// of the driver's answer (a driver adjusts a request it cannot meet instead
// of refusing it), and the text that says what the device offers when it is
// not what was asked for. Pure functions on the uAPI structures.
#pragma once

#include <linux/videodev2.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/interfaces/image_frame.hpp"
#include "hal/interfaces/status.hpp"

namespace navbox::hal::linux_port {

/// The V4L2 fourcc of a pixel format (V4L2_PIX_FMT_GREY for kGrey8).
[[nodiscard]] std::uint32_t v4l2_fourcc_of(PixelFormat format);

/// What a device offered: its pixel formats (VIDIOC_ENUM_FMT) and its answer
/// to the S_FMT request.
struct V4l2FormatOffer {
  static constexpr std::size_t kMaxFormats = 16;
  std::array<std::uint32_t, kMaxFormats> fourccs{};
  std::size_t fourcc_count = 0;
  bool answered = false;  ///< S_FMT answered (the fields below are valid)
  std::uint32_t answer_fourcc = 0;
  std::uint32_t answer_width_px = 0;
  std::uint32_t answer_height_px = 0;

  void add_fourcc(std::uint32_t fourcc);
  [[nodiscard]] bool offers(std::uint32_t fourcc) const;
};

/// The S_FMT request for `wanted` (single-planar capture, progressive).
[[nodiscard]] v4l2_format capture_format_request(const ImageFormat& wanted);

/// Checks the driver's answer to the request; fills `negotiated` (with the
/// driver's stride) on success. kUnsupported when the pixel format, the size
/// or the field order differs, kMalformed when the stride or image size
/// cannot hold the image.
Status check_format_answer(const ImageFormat& wanted, const v4l2_format& answer,
                           ImageFormat& negotiated);

/// "device offers GREY, Y10 ; answered YUYV 640x480", NUL-terminated in
/// text (truncated to fit). Returns the length written.
std::size_t describe_offer(const V4l2FormatOffer& offer, std::span<char> text);

}  // namespace navbox::hal::linux_port
