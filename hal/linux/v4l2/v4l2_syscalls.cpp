// The kernel side of V4l2Syscalls: each call is the system call itself.
#include "hal/linux/v4l2/v4l2_syscalls.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::hal::linux_port {
namespace {

class KernelV4l2Syscalls final : public V4l2Syscalls {
 public:
  int open(const char* path) override {
    const int fd = ::open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    return fd >= 0 ? fd : -errno;
  }
  void close(int fd) override { ::close(fd); }
  int ioctl(int fd, unsigned long request, void* arg) override {
    for (;;) {
      if (::ioctl(fd, request, arg) == 0) return 0;
      if (errno != EINTR) return errno;
    }
  }
  void* mmap(int fd, std::size_t length, std::int64_t offset, int& err) override {
    void* p = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, static_cast<off_t>(offset));
    if (p == MAP_FAILED) {
      err = errno;
      return nullptr;
    }
    return p;
  }
  void munmap(void* address, std::size_t length) override { ::munmap(address, length); }
  int wait_readable(int fd, std::int64_t timeout_ns) override {
    MonotonicDeadline deadline(timeout_ns);
    pollfd pfd{fd, POLLIN, 0};
    for (;;) {
      const int rc = ::ppoll(&pfd, 1, deadline.remaining(), nullptr);
      if (rc >= 0) return rc;
      if (errno != EINTR) return -errno;
    }
  }
};

}  // namespace

V4l2Syscalls& kernel_v4l2_syscalls() {
  static KernelV4l2Syscalls calls;
  return calls;
}

}  // namespace navbox::hal::linux_port
