// The thesis load processes (see load_generator.hpp).
#include "load_generator.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "whetstone.hpp"

namespace navbox::latency {
namespace {

volatile double g_sink = 0;  // keeps the whetstone result alive

[[noreturn]] void filesystem_walker_main(const LoadOptions&) {
  namespace fs = std::filesystem;
  for (;;) {
    std::error_code ec;
    fs::recursive_directory_iterator it("/", fs::directory_options::skip_permission_denied, ec);
    const fs::recursive_directory_iterator end;
    std::uintmax_t visited = 0;
    while (!ec && it != end) {
      const fs::path& p = it->path();
      if (it.depth() == 0 && (p == "/proc" || p == "/sys")) {
        it.disable_recursion_pending();
      } else {
        (void)it->symlink_status(ec);  // lstat, as find does for -type tests
        ++visited;
      }
      it.increment(ec);
      if (ec) {  // a directory vanished or is unreadable: skip it and go on
        ec.clear();
        if (it == end) break;
        it.pop(ec);
      }
    }
    if (visited == 0) ::sleep(1);  // nothing readable: do not spin
  }
}

[[noreturn]] void whetstone_main(const LoadOptions&) {
  for (;;) g_sink = g_sink + run_whetstone(10).checksum;
}

[[noreturn]] void device_polling_main(const LoadOptions& o) {
  const int dev = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  char tmpl[] = "/tmp/navbox-latency-load-XXXXXX";
  const int log = ::mkstemp(tmpl);
  if (log >= 0) ::unlink(tmpl);
  const auto period_ns = static_cast<long long>(1e9 / o.poll_hz);
  timespec next{};
  ::clock_gettime(CLOCK_MONOTONIC, &next);
  char sample[64];
  char block[4096];
  std::memset(block, 0x5a, sizeof block);
  const long long polls_per_write = static_cast<long long>(o.poll_hz / 10.0);
  for (long long n = 0;; ++n) {
    long long ns = next.tv_nsec + period_ns;
    next.tv_sec += static_cast<time_t>(ns / 1'000'000'000);
    next.tv_nsec = static_cast<long>(ns % 1'000'000'000);
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
    }
    if (dev >= 0) (void)!::read(dev, sample, sizeof sample);
    if (log >= 0 && polls_per_write > 0 && n % polls_per_write == 0) {
      if (::lseek(log, 0, SEEK_END) > (64 << 20)) (void)!::ftruncate(log, 0);
      (void)!::write(log, block, sizeof block);
      ::fdatasync(log);
    }
  }
}

}  // namespace

bool LoadGenerator::spawn(void (*main)(const LoadOptions&), const LoadOptions& options, const char* name,
                          std::string& error) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = std::string("fork of the load process '") + name + "' failed: " + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    ::signal(SIGTERM, SIG_DFL);  // the parent's handlers do not apply to the load
    ::signal(SIGINT, SIG_DFL);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(0);  // the parent died before prctl
    ::prctl(PR_SET_NAME, name);
    main(options);
    ::_exit(0);
  }
  children_.push_back(pid);
  if (!description_.empty()) description_ += ", ";
  description_ += name;
  return true;
}

bool LoadGenerator::start(const LoadOptions& options, std::string& error) {
  if (options.filesystem_walker && !spawn(filesystem_walker_main, options, "load-find", error)) return false;
  for (int i = 0; i < options.fpu_processes; ++i) {
    if (!spawn(whetstone_main, options, "load-whetstone", error)) return false;
  }
  if (options.device_polling && !spawn(device_polling_main, options, "load-poll819", error)) return false;
  return true;
}

void LoadGenerator::stop() {
  for (const pid_t pid : children_) ::kill(pid, SIGTERM);
  for (const pid_t pid : children_) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  children_.clear();
}

}  // namespace navbox::latency
