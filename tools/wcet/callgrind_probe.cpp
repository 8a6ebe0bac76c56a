// Callgrind client requests and dump parsing (see the header). The client
// request macros of valgrind/callgrind.h are C macros with C casts, so this
// translation unit silences -Wold-style-cast around them.
#include "tools/wcet/callgrind_probe.hpp"

#include <fstream>
#include <sstream>

#if defined(NAVBOX_WCET_HAVE_CALLGRIND)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <valgrind/callgrind.h>
#pragma GCC diagnostic pop
#endif

extern "C" __attribute__((noinline)) void navbox_wcet_measured(void (*fn)(void*), void* context) {
  fn(context);
  __asm__ volatile("" ::: "memory");  // keeps the call a call (no tail call into fn)
}

namespace navbox::wcet {

bool callgrind_compiled() {
#if defined(NAVBOX_WCET_HAVE_CALLGRIND)
  return true;
#else
  return false;
#endif
}

bool running_on_valgrind() {
#if defined(NAVBOX_WCET_HAVE_CALLGRIND)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
  return RUNNING_ON_VALGRIND != 0;
#pragma GCC diagnostic pop
#else
  return false;
#endif
}

std::string callgrind_command(const std::string& exe, const std::string& dump_base,
                              const std::string& extra_args) {
  return "valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no "
         "--toggle-collect=navbox_wcet_measured --callgrind-out-file=" +
         dump_base + " " + exe + " --callgrind --callgrind-out " + dump_base +
         (extra_args.empty() ? "" : " " + extra_args);
}

std::optional<std::uint64_t> CallgrindSession::measure(void (*fn)(void*), void* context,
                                                       const std::string& label,
                                                       std::string& error) {
#if defined(NAVBOX_WCET_HAVE_CALLGRIND)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  navbox_wcet_measured(fn, context);
  CALLGRIND_DUMP_STATS_AT(label.c_str());
  CALLGRIND_STOP_INSTRUMENTATION;
#pragma GCC diagnostic pop
  ++part_;
  const std::string path = base_ + "." + std::to_string(part_);
  std::ifstream in(path);
  if (!in) {
    error = "cannot read the callgrind dump '" + path +
            "': give valgrind --callgrind-out-file=" + base_ +
            " and this program --callgrind-out " + base_;
    return std::nullopt;
  }
  std::string line;
  std::optional<std::uint64_t> summary;
  while (std::getline(in, line)) {
    for (const char* key : {"totals:", "summary:"}) {
      if (line.rfind(key, 0) == 0) {
        std::istringstream s(line.substr(std::string(key).size()));
        std::uint64_t v = 0;
        if (s >> v) {
          if (std::string(key) == "totals:") return v;
          summary = v;
        }
      }
    }
  }
  if (summary) return summary;
  error = "no totals/summary line in the callgrind dump '" + path + "'";
  return std::nullopt;
#else
  (void)fn;
  (void)context;
  (void)label;
  error = "built without valgrind/callgrind.h: apt-get install valgrind, then reconfigure";
  return std::nullopt;
#endif
}

}  // namespace navbox::wcet
