// The system-call boundary of the V4L2 camera: open, close, ioctl, mmap,
// munmap and poll on a video device node, and nothing else. V4l2Camera and
// its helpers reach the kernel only through this interface, so their logic
// (format negotiation, buffer bookkeeping, control ranges, sequence and
// timestamp handling) runs here against a fake video device too; the product
// uses kernel_v4l2_syscalls(), a one-line wrapper of each call.
#pragma once

#include <cstddef>
#include <cstdint>

namespace navbox::hal::linux_port {

class V4l2Syscalls {
 public:
  virtual ~V4l2Syscalls() = default;
  /// open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC): a descriptor, or -errno.
  virtual int open(const char* path) = 0;
  virtual void close(int fd) = 0;
  /// ioctl(fd, request, arg): 0, or the errno (EINTR retried inside).
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  /// A shared read/write mapping of length bytes at offset, or nullptr with
  /// the errno in err.
  virtual void* mmap(int fd, std::size_t length, std::int64_t offset, int& err) = 0;
  virtual void munmap(void* address, std::size_t length) = 0;
  /// Waits until fd is readable: > 0 readable, 0 timeout (timeout_ns < 0:
  /// forever), -errno on failure (EINTR retried inside).
  virtual int wait_readable(int fd, std::int64_t timeout_ns) = 0;
};

/// The kernel's calls.
V4l2Syscalls& kernel_v4l2_syscalls();

}  // namespace navbox::hal::linux_port
