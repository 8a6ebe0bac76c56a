// PosixRtThread, lock_process_memory, online_cpu_count: see posix_rt_thread.hpp.
#include "hal/linux/posix_rt_thread.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace navbox::hal::linux_port {

/// What start() asks of the kernel once the attributes are checked: SCHED_FIFO
/// and the CPU, each dropped in best effort when refused, with why.
struct RtStartGrant {
  bool fifo = false;
  bool cpu = false;
  char notes[160] = {};  ///< the downgrades, "; "-separated
};

namespace {

/// The least stack a thread gets. ThreadSanitizer needs about 0.9 MB of a
/// thread's stack for itself, more than the boards' 128-256 kB.
std::size_t min_stack_bytes() {
#if defined(__SANITIZE_THREAD__)
  return std::max<std::size_t>(std::size_t{1} << 20, PTHREAD_STACK_MIN);
#else
  return PTHREAD_STACK_MIN;
#endif
}


constexpr int kMaxFifoPriority = 99;

std::size_t page_bytes() {
  const long p = ::sysconf(_SC_PAGESIZE);
  return p > 0 ? static_cast<std::size_t>(p) : 4096;
}

/// Appends text to a fixed report message (truncating, always terminated).
void append_raw(char (&message)[160], const char* text) {
  std::size_t used = std::strlen(message);
  for (; *text != '\0' && used + 1 < sizeof message; ++text) message[used++] = *text;
  message[used] = '\0';
}

/// Appends text as one more item of a "; "-separated list.
void append(char (&message)[160], const char* text) {
  if (message[0] != '\0') append_raw(message, "; ");
  append_raw(message, text);
}

/// A priority outside 0..99: a failure (strict) or SCHED_OTHER (best effort).
Status check_priority(const RtThreadAttributes& attrs, bool strict, RtStartReport& report,
                      RtStartGrant& grant) {
  grant.fifo = attrs.priority != 0;
  if (attrs.priority >= 0 && attrs.priority <= kMaxFifoPriority) return Status::success();
  std::snprintf(report.message, sizeof report.message,
                "priority %d out of range: 0 (SCHED_OTHER) or 1..99 (SCHED_FIFO)", attrs.priority);
  if (strict)
    return Status::failure(
        Errc::kInvalidArgument,
        "rt thread start: priority must be 0 (SCHED_OTHER) or 1..99 (SCHED_FIFO)");
  grant.fifo = false;
  append(grant.notes, report.message);
  return Status::success();
}

/// A CPU that is not online, or outside this process's cpuset (where
/// pthread_create would fail with a bare EINVAL): a failure (strict) or no
/// affinity (best effort).
Status check_cpu(const RtThreadAttributes& attrs, bool strict, RtStartReport& report,
                 RtStartGrant& grant) {
  const int cpus = online_cpu_count();
  grant.cpu = attrs.cpu >= 0;
  if (attrs.cpu < -1 || attrs.cpu >= cpus) {
    std::snprintf(report.message, sizeof report.message,
                  "cpu %d is not online (%d CPUs: 0..%d, or -1 for no affinity)", attrs.cpu, cpus,
                  cpus - 1);
    if (strict)
      return Status::failure(Errc::kInvalidArgument,
                             "rt thread start: cpu is not an online CPU (fix the board file)");
    grant.cpu = false;
    append(grant.notes, report.message);
  }
  if (!grant.cpu) return Status::success();
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (::sched_getaffinity(0, sizeof allowed, &allowed) == 0 &&
      !CPU_ISSET(static_cast<std::size_t>(attrs.cpu), &allowed)) {
    std::snprintf(report.message, sizeof report.message,
                  "cpu %d is online but outside this process's cpuset (see taskset -p / cgroup "
                  "cpuset)",
                  attrs.cpu);
    if (strict)
      return Status::failure(Errc::kPermission,
                             "rt thread start: cpu outside this process's cpuset");
    grant.cpu = false;
    append(grant.notes, report.message);
  }
  return Status::success();
}

/// pthread attributes of one creation attempt: the mapped stack, explicit
/// scheduling (never inherited), the policy and priority granted, the CPU.
void set_thread_attributes(pthread_attr_t& pattr, const RtThreadAttributes& attrs,
                           const RtStartGrant& grant, void* stack_base, std::size_t stack) {
  pthread_attr_setstack(&pattr, stack_base, stack);
  pthread_attr_setinheritsched(&pattr, PTHREAD_EXPLICIT_SCHED);
  sched_param param{};
  param.sched_priority = grant.fifo ? attrs.priority : 0;
  pthread_attr_setschedpolicy(&pattr, grant.fifo ? SCHED_FIFO : SCHED_OTHER);
  pthread_attr_setschedparam(&pattr, &param);
  if (grant.cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(attrs.cpu), &set);
    pthread_attr_setaffinity_np(&pattr, sizeof set, &set);
  }
}

/// The report of a started thread: "name: policy, CPU, stack" and the
/// downgrades, if any.
void write_start_summary(const char* name, const RtThreadAttributes& attrs,
                         const RtStartGrant& grant, std::size_t stack, RtStartReport& report) {
  report.fifo_granted = grant.fifo;
  report.affinity_granted = grant.cpu;
  char summary[96] = {};
  if (grant.fifo)
    std::snprintf(summary, sizeof summary, "%.15s: SCHED_FIFO %d, ", name, attrs.priority);
  else
    std::snprintf(summary, sizeof summary, "%.15s: SCHED_OTHER, ", name);
  if (grant.cpu)
    std::snprintf(summary + std::strlen(summary), sizeof summary - std::strlen(summary),
                  "CPU %d, stack %zu B", attrs.cpu, stack);
  else
    std::snprintf(summary + std::strlen(summary), sizeof summary - std::strlen(summary),
                  "unpinned, stack %zu B", stack);
  report.message[0] = '\0';
  append_raw(report.message, summary);
  if (report.stack_prefaulted) append_raw(report.message, " prefaulted");
  if (grant.notes[0] != '\0') {
    append_raw(report.message, " (downgraded: ");
    append_raw(report.message, grant.notes);
    append_raw(report.message, ")");
  }
}

}  // namespace

int online_cpu_count() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

PosixRtThread::~PosixRtThread() {
  if (joinable_) (void)join();
}

void PosixRtThread::release_stack() {
  if (mapping_ != nullptr) ::munmap(mapping_, mapping_bytes_);
  mapping_ = nullptr;
  mapping_bytes_ = 0;
}

void* PosixRtThread::entry(void* self) {
  auto* t = static_cast<PosixRtThread*>(self);
  // Named from inside, so the body already sees its name.
  pthread_setname_np(pthread_self(), t->name_);
  t->body_(t->arg_);
  t->running_.store(false, std::memory_order_release);
  return nullptr;
}

Status PosixRtThread::map_stack(const RtThreadAttributes& attrs, RtStartReport& report,
                                unsigned char*& stack_base, std::size_t& stack) {
  const std::size_t page = page_bytes();
  stack = std::max<std::size_t>(attrs.stack_bytes, min_stack_bytes());
  stack = (stack + page - 1) / page * page;
  mapping_bytes_ = stack + page;
  mapping_ = ::mmap(nullptr, mapping_bytes_, PROT_READ | PROT_WRITE,
                    MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (mapping_ == MAP_FAILED) {
    mapping_ = nullptr;
    std::snprintf(report.message, sizeof report.message, "stack of %zu B: mmap failed (%s)", stack,
                  std::strerror(errno));
    return Status::failure(Errc::kIo, "rt thread start: stack mmap failed", errno);
  }
  stack_base = static_cast<unsigned char*>(mapping_) + page;
  if (::mprotect(mapping_, page, PROT_NONE) < 0) {
    const int err = errno;
    release_stack();
    return Status::failure(Errc::kIo, "rt thread start: guard page mprotect failed", err);
  }
  if (attrs.prefault_stack) {
    for (std::size_t off = stack; off >= page; off -= page)
      static_cast<volatile unsigned char*>(stack_base)[off - 1] = 0;
    report.stack_prefaulted = true;
  }
  return Status::success();
}

Status PosixRtThread::create_thread(const RtThreadAttributes& attrs, bool strict,
                                    unsigned char* stack_base, std::size_t stack,
                                    RtStartReport& report, RtStartGrant& grant) {
  for (;;) {
    pthread_attr_t pattr;
    pthread_attr_init(&pattr);
    set_thread_attributes(pattr, attrs, grant, stack_base, stack);
    running_.store(true, std::memory_order_release);
    const int rc = pthread_create(&thread_, &pattr, &PosixRtThread::entry, this);
    pthread_attr_destroy(&pattr);
    if (rc == 0) return Status::success();
    running_.store(false, std::memory_order_release);

    if (rc == EPERM && grant.fifo) {
      std::snprintf(report.message, sizeof report.message,
                    "SCHED_FIFO %d refused (EPERM): raise RLIMIT_RTPRIO (ulimit -r) or grant "
                    "CAP_SYS_NICE",
                    attrs.priority);
      if (!strict) {
        grant.fifo = false;
        append(grant.notes, "SCHED_FIFO refused (EPERM), running SCHED_OTHER");
        continue;
      }
      release_stack();
      return Status::failure(Errc::kPermission,
                             "rt thread start: SCHED_FIFO refused (raise RLIMIT_RTPRIO or grant "
                             "CAP_SYS_NICE)",
                             rc);
    }
    std::snprintf(report.message, sizeof report.message, "pthread_create failed: %s%s",
                  std::strerror(rc),
                  rc == EINVAL ? " (is the stack too small for the thread's TLS?)" : "");
    release_stack();
    return Status::failure(rc == EAGAIN ? Errc::kIo : Errc::kInvalidArgument,
                           "rt thread start: pthread_create failed", rc);
  }
}

Status PosixRtThread::start(const RtThreadAttributes& attrs, RtPolicy policy, void (*body)(void*),
                            void* arg, RtStartReport& report) {
  report = RtStartReport{};
  if (joinable_)
    return Status::failure(Errc::kInvalidArgument,
                           "rt thread start: already started (join() first)");
  if (body == nullptr) return Status::failure(Errc::kInvalidArgument, "rt thread start: no body");
  const bool strict = policy == RtPolicy::kStrict;
  RtStartGrant grant;
  Status s = check_priority(attrs, strict, report, grant);
  if (s) s = check_cpu(attrs, strict, report, grant);
  if (!s) return s;
  unsigned char* stack_base = nullptr;
  std::size_t stack = 0;
  s = map_stack(attrs, report, stack_base, stack);
  if (!s) return s;
  body_ = body;
  arg_ = arg;
  std::snprintf(name_, sizeof name_, "%.15s", attrs.name != nullptr ? attrs.name : "rt");
  s = create_thread(attrs, strict, stack_base, stack, report, grant);
  if (!s) return s;
  joinable_ = true;
  write_start_summary(name_, attrs, grant, stack, report);
  return Status::success();
}

Status PosixRtThread::join() {
  if (!joinable_) return Status::failure(Errc::kClosed, "rt thread join: no thread started");
  const int rc = pthread_join(thread_, nullptr);
  if (rc != 0)
    return Status::failure(Errc::kInvalidArgument, "rt thread join: pthread_join failed", rc);
  joinable_ = false;
  running_.store(false, std::memory_order_release);
  release_stack();
  return Status::success();
}

Status lock_process_memory(RtPolicy policy, MemoryLockReport& report) {
  report = MemoryLockReport{};
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    report.locked = true;
    std::snprintf(report.message, sizeof report.message,
                  "mlockall(MCL_CURRENT|MCL_FUTURE) granted");
    return Status::success();
  }
  const int err = errno;
  std::snprintf(report.message, sizeof report.message,
                "mlockall refused (%s): raise RLIMIT_MEMLOCK (ulimit -l unlimited) or grant "
                "CAP_IPC_LOCK",
                std::strerror(err));
  if (policy == RtPolicy::kBestEffort) return Status::success();
  return Status::failure(Errc::kPermission,
                         "mlockall refused (raise RLIMIT_MEMLOCK or grant CAP_IPC_LOCK)", err);
}

}  // namespace navbox::hal::linux_port
