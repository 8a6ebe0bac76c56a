#include "companion/stereo/offload/shared_memory_mapping.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

namespace navbox::stereo::offload {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& name) {
  throw std::system_error(errno, std::generic_category(), what + " " + name);
}

/// Maps fd whole and closes it (the mapping keeps the object).
void* map_and_close(int fd, std::size_t bytes, const std::string& name) {
  void* data = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  const int map_errno = errno;
  close(fd);
  if (data == MAP_FAILED) {
    errno = map_errno;
    fail("mmap of shared memory", name);
  }
  return data;
}

}  // namespace

SharedMemoryMapping SharedMemoryMapping::create(const std::string& name, std::size_t bytes) {
  const int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, S_IRUSR | S_IWUSR);
  if (fd < 0) fail("shm_open (create) of", name);
  if (ftruncate(fd, static_cast<off_t>(bytes)) != 0) {
    const int truncate_errno = errno;
    close(fd);
    shm_unlink(name.c_str());
    errno = truncate_errno;
    fail("ftruncate of shared memory", name);
  }
  try {
    return SharedMemoryMapping(name, map_and_close(fd, bytes, name), bytes, true);
  } catch (...) {
    shm_unlink(name.c_str());
    throw;
  }
}

SharedMemoryMapping SharedMemoryMapping::attach(const std::string& name) {
  const int fd = shm_open(name.c_str(), O_RDWR, 0);
  if (fd < 0) fail("shm_open of", name);
  struct stat info {};
  const int stat_errno = fstat(fd, &info) != 0 ? errno : (info.st_size <= 0 ? EINVAL : 0);
  if (stat_errno != 0) {
    close(fd);
    errno = stat_errno;
    fail("fstat of shared memory (empty or unreadable)", name);
  }
  const auto bytes = static_cast<std::size_t>(info.st_size);
  return SharedMemoryMapping(name, map_and_close(fd, bytes, name), bytes, false);
}

SharedMemoryMapping::SharedMemoryMapping(std::string name, void* data, std::size_t bytes,
                                         bool owns_name)
    : name_(std::move(name)), data_(data), bytes_(bytes), owns_name_(owns_name) {}

SharedMemoryMapping::SharedMemoryMapping(SharedMemoryMapping&& other) noexcept
    : name_(std::move(other.name_)),
      data_(std::exchange(other.data_, nullptr)),
      bytes_(std::exchange(other.bytes_, 0)),
      owns_name_(std::exchange(other.owns_name_, false)) {}

SharedMemoryMapping& SharedMemoryMapping::operator=(SharedMemoryMapping&& other) noexcept {
  if (this != &other) {
    release();
    name_ = std::move(other.name_);
    data_ = std::exchange(other.data_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
    owns_name_ = std::exchange(other.owns_name_, false);
  }
  return *this;
}

SharedMemoryMapping::~SharedMemoryMapping() { release(); }

void SharedMemoryMapping::unlink_name() {
  if (!name_.empty()) shm_unlink(name_.c_str());
  owns_name_ = false;
}

void SharedMemoryMapping::release() noexcept {
  if (data_ != nullptr) munmap(data_, bytes_);
  if (owns_name_) shm_unlink(name_.c_str());
  data_ = nullptr;
  owns_name_ = false;
}

}  // namespace navbox::stereo::offload
