// The host's handle on the accelerator process: started with posix_spawn,
// watched without blocking (waitpid WNOHANG, which also reaps it), stopped
// with SIGTERM and, after a grace period, SIGKILL.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace navbox::stereo::offload {

/// The path of program_name in the folder of the running executable
/// (/proc/self/exe); "" when that folder cannot be read.
[[nodiscard]] std::string program_beside_running_executable(std::string_view program_name);

class AcceleratorProcess {
 public:
  AcceleratorProcess() = default;
  AcceleratorProcess(const AcceleratorProcess&) = delete;
  AcceleratorProcess& operator=(const AcceleratorProcess&) = delete;
  /// Stops a running process.
  ~AcceleratorProcess();

  /// Starts program with arguments (argv[0] is program) and the default
  /// signal dispositions and an empty signal mask. Throws std::system_error
  /// when it cannot be started (no such file, not executable).
  void start(const std::string& program, const std::vector<std::string>& arguments);

  /// Whether the process still runs; reaps it once it has exited. Makes one
  /// waitpid(WNOHANG) call and allocates nothing.
  [[nodiscard]] bool running();

  /// SIGTERM, up to grace_ms for it to exit, then SIGKILL; reaps it.
  void stop(std::int64_t grace_ms);

  /// The running process' id, or -1.
  [[nodiscard]] pid_t pid() const { return pid_; }
  /// How the last process ended ("exit status 2", "signal 9"), or "" while
  /// one runs or none was started.
  [[nodiscard]] std::string end_description() const;

 private:
  void note_exit(int wait_status);

  pid_t pid_ = -1;
  bool ended_ = false;
  int wait_status_ = 0;
};

}  // namespace navbox::stereo::offload
