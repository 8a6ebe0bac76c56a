#include "companion/stereo/offload/accelerator_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <system_error>

extern char** environ;

namespace navbox::stereo::offload {
namespace {

/// posix_spawn attributes: default SIGTERM/SIGINT/SIGPIPE/SIGCHLD actions and an empty signal mask,
/// whatever the host process has set for itself.
struct SpawnAttributes {
  posix_spawnattr_t attributes{};
  SpawnAttributes() {
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    for (int signal_number : {SIGTERM, SIGINT, SIGPIPE, SIGCHLD})
      sigaddset(&defaults, signal_number);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    sigset_t empty;
    sigemptyset(&empty);
    posix_spawnattr_setsigmask(&attributes, &empty);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attributes); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
};

void sleep_ms(long ms) {
  const timespec pause{0, ms * 1'000'000};
  nanosleep(&pause, nullptr);
}

}  // namespace

std::string program_beside_running_executable(std::string_view program_name) {
  char path[4096];
  const ssize_t length = readlink("/proc/self/exe", path, sizeof path - 1);
  if (length <= 0) return {};
  std::string folder(path, static_cast<std::size_t>(length));
  const std::size_t slash = folder.rfind('/');
  if (slash == std::string::npos) return {};
  folder.resize(slash + 1);
  return folder.append(program_name);
}

AcceleratorProcess::~AcceleratorProcess() { stop(2000); }

void AcceleratorProcess::start(const std::string& program,
                               const std::vector<std::string>& arguments) {
  if (pid_ > 0) stop(2000);
  std::vector<char*> argv;
  argv.reserve(arguments.size() + 2);
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const SpawnAttributes spawn_attributes;
  pid_t child = -1;
  const int error = posix_spawn(&child, program.c_str(), nullptr, &spawn_attributes.attributes,
                                argv.data(), environ);
  if (error != 0)
    throw std::system_error(error, std::generic_category(), "posix_spawn of " + program);
  pid_ = child;
  ended_ = false;
  wait_status_ = 0;
}

bool AcceleratorProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t reaped = waitpid(pid_, &status, WNOHANG);
  if (reaped == 0) return true;
  // reaped == pid_: it exited; -1 (ECHILD): someone else reaped it (SIGCHLD ignored).
  note_exit(reaped == pid_ ? status : 0);
  return false;
}

void AcceleratorProcess::stop(std::int64_t grace_ms) {
  if (!running()) return;
  kill(pid_, SIGTERM);
  for (std::int64_t waited_ms = 0; waited_ms < grace_ms; ++waited_ms) {
    sleep_ms(1);
    if (!running()) return;
  }
  kill(pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  note_exit(status);
}

void AcceleratorProcess::note_exit(int wait_status) {
  pid_ = -1;
  ended_ = true;
  wait_status_ = wait_status;
}

std::string AcceleratorProcess::end_description() const {
  if (!ended_) return {};
  if (WIFSIGNALED(wait_status_)) return "signal " + std::to_string(WTERMSIG(wait_status_));
  return "exit status " + std::to_string(WEXITSTATUS(wait_status_));
}

}  // namespace navbox::stereo::offload
