// The load under which the thesis measured its scheduling latency (Paper 3
// §3.2, Fig. 6, footnote 11: "traversing the filesystem with find /,
// whetstone floating-point benchmark, polling IMU at 819 Hz"), as non-RT
// child processes (SCHED_OTHER, memory not locked, killed when the parent
// dies): a file-system walker that lstat()s every entry of / again and again
// (pseudo file systems /proc and /sys are skipped), N whetstone processes, and
// a device-polling process that reads a character device (/dev/urandom) at
// 819 Hz on an absolute schedule and writes and fdatasync()s 4 KiB to a
// temporary file ten times a second (the IMU log of the box).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace navbox::latency {

struct LoadOptions {
  int fpu_processes = 1;
  bool filesystem_walker = true;
  bool device_polling = true;
  double poll_hz = 819.0;
};

class LoadGenerator {
 public:
  LoadGenerator() = default;
  LoadGenerator(const LoadGenerator&) = delete;
  LoadGenerator& operator=(const LoadGenerator&) = delete;
  ~LoadGenerator() { stop(); }

  /// Forks the load processes. Call before any thread is started. False with
  /// `error` set when a fork fails (the processes already started keep running
  /// until stop()).
  bool start(const LoadOptions& options, std::string& error);
  /// Terminates and reaps the children (idempotent).
  void stop();
  [[nodiscard]] std::size_t process_count() const { return children_.size(); }
  /// "find-walker, whetstone x1, poll-819Hz" for the log.
  [[nodiscard]] std::string describe() const { return description_; }

 private:
  bool spawn(void (*main)(const LoadOptions&), const LoadOptions& options, const char* name, std::string& error);

  std::vector<pid_t> children_;
  std::string description_;
};

}  // namespace navbox::latency
