// Format negotiation: see v4l2_format.hpp.
#include "hal/linux/v4l2/v4l2_format.hpp"

#include <cstdio>

namespace navbox::hal::linux_port {

std::uint32_t v4l2_fourcc_of(PixelFormat format) {
  switch (format) {
    case PixelFormat::kGrey8: return V4L2_PIX_FMT_GREY;
  }
  return 0;
}

void V4l2FormatOffer::add_fourcc(std::uint32_t fourcc) {
  if (fourcc_count < kMaxFormats && !offers(fourcc)) fourccs[fourcc_count++] = fourcc;
}

bool V4l2FormatOffer::offers(std::uint32_t fourcc) const {
  for (std::size_t i = 0; i < fourcc_count; ++i) {
    if (fourccs[i] == fourcc) return true;
  }
  return false;
}

v4l2_format capture_format_request(const ImageFormat& wanted) {
  v4l2_format f{};
  f.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  f.fmt.pix.width = wanted.width_px;
  f.fmt.pix.height = wanted.height_px;
  f.fmt.pix.pixelformat = v4l2_fourcc_of(wanted.pixel);
  f.fmt.pix.field = V4L2_FIELD_NONE;
  f.fmt.pix.bytesperline = wanted.stride_bytes;
  return f;
}

Status check_format_answer(const ImageFormat& wanted, const v4l2_format& answer,
                           ImageFormat& negotiated) {
  const v4l2_pix_format& p = answer.fmt.pix;
  if (answer.type != V4L2_BUF_TYPE_VIDEO_CAPTURE) {
    return Status::failure(Errc::kMalformed, "v4l2 S_FMT: answer is not a capture format");
  }
  if (p.pixelformat != v4l2_fourcc_of(wanted.pixel)) {
    return Status::failure(Errc::kUnsupported, "v4l2 S_FMT: the device does not stream the pixel format asked for");
  }
  if (p.width != wanted.width_px || p.height != wanted.height_px) {
    return Status::failure(Errc::kUnsupported, "v4l2 S_FMT: the device does not stream the image size asked for");
  }
  if (p.field != V4L2_FIELD_NONE && p.field != V4L2_FIELD_ANY) {
    return Status::failure(Errc::kUnsupported, "v4l2 S_FMT: the device streams interlaced fields");
  }
  const std::uint32_t row_bytes = wanted.width_px * bytes_per_pixel(wanted.pixel);
  const std::uint32_t stride = p.bytesperline == 0 ? row_bytes : p.bytesperline;
  if (stride < row_bytes) {
    return Status::failure(Errc::kMalformed, "v4l2 S_FMT: bytesperline shorter than a row");
  }
  if (p.sizeimage != 0 && p.sizeimage < stride * p.height) {
    return Status::failure(Errc::kMalformed, "v4l2 S_FMT: sizeimage smaller than the image");
  }
  negotiated = wanted;
  negotiated.stride_bytes = stride;
  return Status::success();
}

namespace {

// A fourcc as its four characters, trailing blanks dropped ("Y10 " -> "Y10").
void fourcc_text(std::uint32_t fourcc, char (&out)[5]) {
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xFFu);
    out[i] = (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  out[4] = '\0';
  for (int i = 3; i > 0 && out[i] == ' '; --i) out[i] = '\0';
}

}  // namespace

std::size_t describe_offer(const V4l2FormatOffer& offer, std::span<char> text) {
  if (text.empty()) return 0;
  std::size_t used = 0;
  auto append = [&](const char* s) {
    const int n = std::snprintf(text.data() + used, text.size() - used, "%s", s);
    if (n > 0) used = std::min(text.size() - 1, used + static_cast<std::size_t>(n));
  };
  char four[5];
  append("device offers");
  if (offer.fourcc_count == 0) append(" no capture format");
  for (std::size_t i = 0; i < offer.fourcc_count; ++i) {
    fourcc_text(offer.fourccs[i], four);
    append(i == 0 ? " " : ", ");
    append(four);
  }
  if (offer.answered) {
    fourcc_text(offer.answer_fourcc, four);
    char size[48];
    std::snprintf(size, sizeof size, "; answered %s %ux%u", four, offer.answer_width_px,
                  offer.answer_height_px);
    append(size);
  }
  return used;
}

}  // namespace navbox::hal::linux_port
