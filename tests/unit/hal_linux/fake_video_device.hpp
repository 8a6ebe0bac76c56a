// A fake V4L2 capture device behind the V4l2Syscalls boundary, for the
// tests only: it answers the ioctls a capture driver answers (QUERYCAP,
// ENUM_FMT, S_FMT with a driver's adjustment, QUERYCTRL/S_CTRL/G_CTRL with
// range checks, REQBUFS, QUERYBUF, mmap, QBUF/DQBUF, STREAMON/OFF) on
// buffers in memory. The test plays the sensor with capture().
#pragma once

#include <linux/videodev2.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "hal/linux/v4l2/v4l2_syscalls.hpp"

namespace navbox::hal::linux_port::testing {

struct FakeControl {
  std::int32_t minimum = 0, maximum = 0, step = 1, value = 0;
  bool disabled = false;
};

class FakeVideoDevice final : public V4l2Syscalls {
 public:
  static constexpr int kFd = 42;
  std::string node = "/dev/video7";
  std::uint32_t capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  std::vector<std::uint32_t> fourccs{V4L2_PIX_FMT_GREY};
  std::uint32_t width_px = 752, height_px = 480, row_padding_bytes = 0;
  std::map<std::uint32_t, FakeControl> controls{
      {V4L2_CID_EXPOSURE_ABSOLUTE, {1, 320, 1, 100}},
      {V4L2_CID_GAIN, {16, 64, 1, 16}},
      {V4L2_CID_EXPOSURE_AUTO, {0, 3, 1, V4L2_EXPOSURE_APERTURE_PRIORITY}}};
  std::uint32_t max_buffers_granted = 32;
  std::uint32_t timestamp_flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_SOE;

  // Observations.
  bool is_open = false, streaming = false;
  int maps = 0, unmaps = 0, qbufs = 0;
  std::vector<std::vector<std::uint8_t>> memory;

  /// The sensor exposes into the oldest queued buffer; false if none is queued.
  bool capture(std::uint32_t sequence, std::int64_t t_ns, std::uint8_t fill, std::uint32_t extra_flags = 0,
               std::int64_t short_by = 0) {
    if (!streaming || queued_.empty()) return false;
    const std::uint32_t i = queued_.front();
    queued_.pop_front();
    std::memset(memory[i].data(), fill, memory[i].size());
    v4l2_buffer b{};
    b.index = i;
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.sequence = sequence;
    b.bytesused = static_cast<std::uint32_t>(static_cast<std::int64_t>(sizeimage()) - short_by);
    b.flags = timestamp_flags | extra_flags | V4L2_BUF_FLAG_DONE;
    b.timestamp.tv_sec = t_ns / 1'000'000'000;
    b.timestamp.tv_usec = (t_ns % 1'000'000'000) / 1000;
    done_.push_back(b);
    return true;
  }
  [[nodiscard]] std::size_t queued() const { return queued_.size(); }

  int open(const char* path) override {
    if (node != path) return -ENOENT;
    is_open = true;
    return kFd;
  }
  void close(int fd) override {
    if (fd == kFd) is_open = false;
  }
  void* mmap(int fd, std::size_t length, std::int64_t offset, int& err) override {
    const auto i = static_cast<std::size_t>(offset / kPage);
    if (fd != kFd || i >= memory.size() || length != memory[i].size()) {
      err = EINVAL;
      return nullptr;
    }
    ++maps;
    return memory[i].data();
  }
  void munmap(void*, std::size_t) override { ++unmaps; }
  int wait_readable(int, std::int64_t) override { return done_.empty() ? 0 : 1; }

  int ioctl(int fd, unsigned long request, void* arg) override {
    if (fd != kFd || !is_open) return EBADF;
    switch (request) {
      case VIDIOC_QUERYCAP: {
        auto* c = static_cast<v4l2_capability*>(arg);
        *c = {};
        c->capabilities = capabilities | V4L2_CAP_DEVICE_CAPS;
        c->device_caps = capabilities;
        return 0;
      }
      case VIDIOC_ENUM_FMT: {
        auto* d = static_cast<v4l2_fmtdesc*>(arg);
        if (d->index >= fourccs.size()) return EINVAL;
        d->pixelformat = fourccs[d->index];
        return 0;
      }
      case VIDIOC_S_FMT: return set_format(*static_cast<v4l2_format*>(arg));
      case VIDIOC_QUERYCTRL: {
        auto* q = static_cast<v4l2_queryctrl*>(arg);
        const auto it = controls.find(q->id);
        if (it == controls.end()) return EINVAL;
        q->minimum = it->second.minimum;
        q->maximum = it->second.maximum;
        q->step = it->second.step;
        q->flags = it->second.disabled ? V4L2_CTRL_FLAG_DISABLED : 0;
        return 0;
      }
      case VIDIOC_S_CTRL: {
        auto* c = static_cast<v4l2_control*>(arg);
        const auto it = controls.find(c->id);
        if (it == controls.end()) return EINVAL;
        if (c->value < it->second.minimum || c->value > it->second.maximum) return ERANGE;
        it->second.value = c->value;
        return 0;
      }
      case VIDIOC_G_CTRL: {
        auto* c = static_cast<v4l2_control*>(arg);
        const auto it = controls.find(c->id);
        if (it == controls.end()) return EINVAL;
        c->value = it->second.value;
        return 0;
      }
      case VIDIOC_REQBUFS: {
        auto* r = static_cast<v4l2_requestbuffers*>(arg);
        if (r->memory != V4L2_MEMORY_MMAP || streaming) return streaming ? EBUSY : EINVAL;
        r->count = std::min(r->count, max_buffers_granted);
        memory.assign(r->count, std::vector<std::uint8_t>(sizeimage()));
        queued_.clear();
        done_.clear();
        return 0;
      }
      case VIDIOC_QUERYBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= memory.size()) return EINVAL;
        b->length = static_cast<std::uint32_t>(memory[b->index].size());
        b->m.offset = static_cast<std::uint32_t>(b->index * kPage);
        return 0;
      }
      case VIDIOC_QBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= memory.size() || is_queued(b->index)) return EINVAL;
        queued_.push_back(b->index);
        ++qbufs;
        return 0;
      }
      case VIDIOC_DQBUF: {
        if (!streaming) return EINVAL;
        if (done_.empty()) return queued_.empty() ? EINVAL : EAGAIN;
        *static_cast<v4l2_buffer*>(arg) = done_.front();
        done_.pop_front();
        return 0;
      }
      case VIDIOC_STREAMON: streaming = true; return 0;
      case VIDIOC_STREAMOFF:
        streaming = false;
        queued_.clear();
        done_.clear();
        return 0;
      default: return ENOTTY;
    }
  }

 private:
  static constexpr std::int64_t kPage = 1 << 20;
  [[nodiscard]] std::uint32_t stride() const { return width_px + row_padding_bytes; }
  [[nodiscard]] std::uint32_t sizeimage() const { return stride() * height_px; }
  [[nodiscard]] bool is_queued(std::uint32_t i) const {
    for (std::uint32_t q : queued_) if (q == i) return true;
    for (const v4l2_buffer& b : done_) if (b.index == i) return true;
    return false;
  }
  int set_format(v4l2_format& f) {
    if (f.type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return EINVAL;
    bool known = false;
    for (std::uint32_t c : fourccs) known = known || c == f.fmt.pix.pixelformat;
    if (!known) f.fmt.pix.pixelformat = fourccs.front();  // a driver adjusts, it does not refuse
    f.fmt.pix.width = width_px;
    f.fmt.pix.height = height_px;
    f.fmt.pix.field = V4L2_FIELD_NONE;
    f.fmt.pix.bytesperline = stride();
    f.fmt.pix.sizeimage = sizeimage();
    return 0;
  }

  std::deque<std::uint32_t> queued_;
  std::deque<v4l2_buffer> done_;
};

}  // namespace navbox::hal::linux_port::testing
