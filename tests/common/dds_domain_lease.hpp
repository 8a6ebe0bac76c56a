// DDS domain ids for tests that run processes over Cyclone DDS, allocated so
// that tests running in parallel (ctest -j, several checkouts on one machine)
// never share one: a lease holds an exclusive flock on a lock file of its id
// for its lifetime, and the kernel drops it when the process ends, however it
// ends.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace navbox::test {

class DdsDomainLease {
 public:
  /// The first free id of [kFirst, kLast]; a test failure when all are held.
  DdsDomainLease() {
    for (std::uint32_t id = kFirst; id <= kLast; ++id) {
      const std::string path = "/tmp/navbox-test-dds-domain-" + std::to_string(id) + ".lock";
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        id_ = id;
        return;
      }
      ::close(fd);
    }
    ADD_FAILURE() << "every DDS domain id " << kFirst << ".." << kLast << " is held by another test process";
  }
  ~DdsDomainLease() {
    if (fd_ >= 0) ::close(fd_);
  }
  DdsDomainLease(const DdsDomainLease&) = delete;
  DdsDomainLease& operator=(const DdsDomainLease&) = delete;

  [[nodiscard]] std::uint32_t id() const { return id_; }
  [[nodiscard]] std::string str() const { return std::to_string(id_); }

  static constexpr std::uint32_t kFirst = 100;  ///< below: the boards' own domains
  static constexpr std::uint32_t kLast = 229;   ///< the highest id navbox-vo accepts

 private:
  int fd_ = -1;
  std::uint32_t id_ = kFirst;
};

}  // namespace navbox::test
