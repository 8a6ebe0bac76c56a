// Instruction counts without hardware counters: the measured step runs inside
// one non-inlined function, navbox_wcet_measured(), which callgrind collects
// (--toggle-collect) while the client requests of valgrind/callgrind.h switch
// instrumentation on around it and dump the counts after it. The dump files
// (<base>.1, <base>.2, ... in the order of the dumps) are read back here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

/// Every timed step runs through this function, natively and under callgrind.
extern "C" void navbox_wcet_measured(void (*fn)(void*), void* context);

namespace navbox::wcet {

/// Whether valgrind/callgrind.h was found when this program was built.
bool callgrind_compiled();
/// Whether the program runs under valgrind now.
bool running_on_valgrind();

/// The exact command line that produces the counts with callgrind.
std::string callgrind_command(const std::string& exe, const std::string& dump_base,
                              const std::string& extra_args);

class CallgrindSession {
 public:
  /// `dump_base` must be the --callgrind-out-file given to valgrind.
  explicit CallgrindSession(std::string dump_base) : base_(std::move(dump_base)) {}

  /// Runs fn(context) once, instrumented, and returns its instruction count
  /// (callgrind's Ir), or nothing with `error` set.
  std::optional<std::uint64_t> measure(void (*fn)(void*), void* context, const std::string& label,
                                       std::string& error);

 private:
  std::string base_;
  int part_ = 0;
};

}  // namespace navbox::wcet
