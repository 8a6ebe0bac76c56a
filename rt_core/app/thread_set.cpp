#include "rt_core/app/thread_set.hpp"

#include <cstdio>

namespace navbox::app {

int start_failure(const char* what, const hal::Status& s, const char* hint) {
  std::fprintf(stderr, "navbox-rt: %s: %s%s%s", what, hal::describe(s.code), s.what && s.what[0] ? " (" : "",
               s.what ? s.what : "");
  if (s.what && s.what[0]) std::fputc(')', stderr);
  if (s.sys_errno) std::fprintf(stderr, " [errno %d]", s.sys_errno);
  std::fputc('\n', stderr);
  if (hint) std::fprintf(stderr, "  %s\n", hint);
  return 1;
}

bool ThreadSet::start(const hal::RtThreadAttributes& attrs, hal::RtPolicy policy, void (*body)(void*), void* arg) {
  threads_.push_back(std::make_unique<hal::linux_port::PosixRtThread>());
  hal::linux_port::RtStartReport report;
  const hal::Status s = threads_.back()->start(attrs, policy, body, arg, report);
  if (!s) {
    start_failure(attrs.name, s,
                  "SCHED_FIFO needs root or CAP_SYS_NICE and an rtprio limit (ulimit -r); "
                  "pass --best-effort to run without real-time scheduling");
    if (report.message[0]) std::fprintf(stderr, "  %s\n", report.message);
    threads_.pop_back();
    return false;
  }
  if (attrs.priority > 0 && (!report.fifo_granted || (attrs.cpu >= 0 && !report.affinity_granted))) {
    std::fprintf(stderr, "navbox-rt: WARNING: thread %s runs best-effort: %s\n", attrs.name, report.message);
    downgraded_ = true;
  }
  return true;
}

void ThreadSet::stop() {
  channels_.stop.store(true);
  for (auto it = threads_.rbegin(); it != threads_.rend(); ++it) (void)(*it)->join();
  threads_.clear();
}

}  // namespace navbox::app
