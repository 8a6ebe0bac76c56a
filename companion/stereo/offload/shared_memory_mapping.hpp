// A POSIX shared-memory object mapped into this process (shm_open + mmap):
// the host creates it under a fresh name, the accelerator attaches to it by
// that name. The creator removes the name (shm_unlink) when it goes away;
// either side may remove it earlier with unlink_name().
#pragma once

#include <cstddef>
#include <string>

namespace navbox::stereo::offload {

class SharedMemoryMapping {
 public:
  /// A new object of `bytes` zero bytes (O_EXCL: the name must be free).
  /// Throws std::system_error.
  static SharedMemoryMapping create(const std::string& name, std::size_t bytes);
  /// The object of that name, mapped whole. Throws std::system_error.
  static SharedMemoryMapping attach(const std::string& name);

  SharedMemoryMapping(SharedMemoryMapping&& other) noexcept;
  SharedMemoryMapping& operator=(SharedMemoryMapping&& other) noexcept;
  SharedMemoryMapping(const SharedMemoryMapping&) = delete;
  SharedMemoryMapping& operator=(const SharedMemoryMapping&) = delete;
  /// Unmaps; removes the name if this side created it and it is still there.
  ~SharedMemoryMapping();

  [[nodiscard]] void* data() const { return data_; }
  [[nodiscard]] std::size_t bytes() const { return bytes_; }
  [[nodiscard]] const std::string& name() const { return name_; }

  /// Removes the name now (the mapping stays valid).
  void unlink_name();

 private:
  SharedMemoryMapping(std::string name, void* data, std::size_t bytes, bool owns_name);
  void release() noexcept;

  std::string name_;
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
  bool owns_name_ = false;
};

}  // namespace navbox::stereo::offload
