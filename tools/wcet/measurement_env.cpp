// Implementation of the machine side of a WCET measurement (see the header).
#include "tools/wcet/measurement_env.hpp"

#include <linux/perf_event.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace navbox::wcet {

namespace {

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

int last_allowed_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return -1;
  int last = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) last = c;
  }
  return last;
}

bool set_fifo(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  return sched_setscheduler(0, SCHED_FIFO, &p) == 0;
}

void set_other() {
  sched_param p{};
  p.sched_priority = 0;
  sched_setscheduler(0, SCHED_OTHER, &p);
}

int g_fifo_priority = 0;

}  // namespace

SchedulingReport prepare_scheduling(int cpu, int priority, bool want_fifo) {
  SchedulingReport r;
  const int target = cpu >= 0 ? cpu : last_allowed_cpu();
  if (target >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(target, &set);
    if (sched_setaffinity(0, sizeof(set), &set) == 0) {
      r.cpu = target;
    } else {
      r.notes += errno_text("sched_setaffinity") + "; ";
    }
  }
  if (want_fifo) {
    if (set_fifo(priority)) {
      r.fifo = true;
      r.fifo_priority = priority;
      g_fifo_priority = priority;
      set_other();  // held only inside FifoSection
    } else {
      r.notes +=
          errno_text("sched_setscheduler(SCHED_FIFO)") + " (run as root or with CAP_SYS_NICE); ";
    }
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.memory_locked = true;
  } else {
    r.notes += errno_text("mlockall") + "; ";
  }
  return r;
}

FifoSection::FifoSection(const SchedulingReport& s) {
  if (s.fifo) active_ = set_fifo(s.fifo_priority);
}

FifoSection::~FifoSection() {
  if (active_) set_other();
}

LlcInfo detect_llc() {
  LlcInfo best;
  int best_level = 0;
  for (int i = 0; i < 16; ++i) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(i) + "/";
    std::ifstream level_file(dir + "level"), size_file(dir + "size"), type_file(dir + "type");
    int level = 0;
    std::string size, type;
    if (!(level_file >> level) || !(size_file >> size)) continue;
    type_file >> type;
    if (type == "Instruction") continue;
    std::size_t bytes = std::strtoull(size.c_str(), nullptr, 10);
    if (!size.empty() && (size.back() == 'K' || size.back() == 'k')) bytes *= 1024;
    if (!size.empty() && size.back() == 'M') bytes *= 1024 * 1024;
    if (level > best_level && bytes > 0) {
      best_level = level;
      best.bytes = bytes;
      best.source = dir + "size (L" + std::to_string(level) + ")";
    }
  }
  if (best.bytes > 0) return best;
  const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
  if (l3 > 0) return {std::size_t(l3), "sysconf(_SC_LEVEL3_CACHE_SIZE) (no cache info in sysfs)"};
  const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
  if (l2 > 0) return {std::size_t(l2), "sysconf(_SC_LEVEL2_CACHE_SIZE) (no L3 reported)"};
  return {std::size_t(32) << 20, "assumed 32 MiB (neither sysfs nor sysconf report a cache size)"};
}

CacheFlusher::CacheFlusher(std::size_t bytes)
    : bytes_(bytes), buffer_(std::make_unique<unsigned char[]>(bytes)) {
  std::memset(buffer_.get(), 1, bytes_);  // fault every page in now
}

void CacheFlusher::flush() {
  ++round_;
  volatile unsigned char* b = buffer_.get();
  for (std::size_t i = 0; i < bytes_; i += 64) b[i] = round_;
}

InstructionCounter::InstructionCounter() {
  perf_event_attr attr{};
  attr.type = PERF_TYPE_HARDWARE;
  attr.size = sizeof(attr);
  attr.config = PERF_COUNT_HW_INSTRUCTIONS;
  attr.disabled = 1;
  attr.exclude_kernel = 1;
  attr.exclude_hv = 1;
  const long fd = syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0);
  if (fd < 0) {
    why_ = errno_text("perf_event_open(PERF_COUNT_HW_INSTRUCTIONS)");
    return;
  }
  fd_ = int(fd);
  // A virtual machine may accept the event but never count: probe it.
  start();
  volatile double x = 1.0;
  for (int i = 0; i < 1000; ++i) x = x * 1.0000001;
  if (stop() == 0) {
    close(fd_);
    fd_ = -1;
    why_ = "perf_event_open accepted PERF_COUNT_HW_INSTRUCTIONS but counted nothing";
  }
}

InstructionCounter::~InstructionCounter() {
  if (fd_ >= 0) close(fd_);
}

void InstructionCounter::start() {
  if (fd_ < 0) return;
  ioctl(fd_, PERF_EVENT_IOC_RESET, 0);
  ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
}

std::uint64_t InstructionCounter::stop() {
  if (fd_ < 0) return 0;
  ioctl(fd_, PERF_EVENT_IOC_DISABLE, 0);
  std::uint64_t count = 0;
  if (read(fd_, &count, sizeof(count)) != ssize_t(sizeof(count))) return 0;
  return count;
}

}  // namespace navbox::wcet
