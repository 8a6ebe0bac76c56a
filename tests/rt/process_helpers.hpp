// Child processes and JSON reports for the navbox-rt tests.
#pragma once

#include <fcntl.h>
#include <pwd.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace navbox::rt_test {

/// Starts args[0]; stderr goes to stderr_file if given. unprivileged: the
/// child drops to user nobody with no real-time priority allowed.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& stderr_file = {},
                   bool unprivileged = false) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!stderr_file.empty()) {
      const int fd = open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) dup2(fd, 2);
    }
    if (unprivileged) {
      const rlimit none{0, 0};
      setrlimit(RLIMIT_RTPRIO, &none);
      const passwd* nobody = getpwnam("nobody");
      if (nobody == nullptr || setgid(nobody->pw_gid) != 0 || setuid(nobody->pw_uid) != 0) _exit(126);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

/// Whether user nobody (what spawn(..., unprivileged = true) runs as) may
/// execute `path`: not when a folder above it is private (mktemp -d is 0700).
inline bool unprivileged_can_execute(const std::string& path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const passwd* nobody = getpwnam("nobody");
    if (nobody == nullptr || setgid(nobody->pw_gid) != 0 || setuid(nobody->pw_uid) != 0) _exit(2);
    _exit(access(path.c_str(), X_OK) == 0 ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// Exit status, or 128 + signal.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Exit statuses of a navbox-rt run beside a navbox-vo (`--source sim`).
struct RunWithVo {
  int rt = -1;  ///< -1: a process did not start
  int vo = -1;
};

/// Runs navbox-rt (rt_args, its executable first) to its end beside
/// `vo_exe --source sim` on the same DDS domain, then stops the VO with SIGTERM.
inline RunWithVo run_with_vo(const std::string& vo_exe, const std::string& domain,
                             const std::vector<std::string>& rt_args) {
  RunWithVo r;
  const pid_t vo = spawn({vo_exe, "--source", "sim", "--domain", domain, "--loopback", "--f", "14.6"});
  if (vo <= 0) return r;
  const pid_t rt = spawn(rt_args);
  if (rt > 0) r.rt = wait_exit(rt);
  kill(vo, SIGTERM);
  r.vo = wait_exit(vo);
  return r;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The JSON report in `path`: an object, or null (after a test failure) when
/// the file is missing or not JSON. Read members with .at(), which throws (and
/// fails the test) when a key is missing.
inline nlohmann::json read_report(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    ADD_FAILURE() << path << ": not a JSON report (" << e.what() << "): " << text.substr(0, 200);
    return nullptr;
  }
}

}  // namespace navbox::rt_test
