#include "sim/plots/plot_script.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

extern char** environ;

namespace navbox::plots {

namespace {

// The scripts exit with this status when matplotlib cannot be imported.
constexpr int kMatplotlibMissingStatus = 3;
constexpr const char* kInstallHint = "sudo apt-get install python3 python3-matplotlib";

}  // namespace

std::filesystem::path report_script(std::string_view name) {
  return std::filesystem::path(NAVBOX_PLOT_SCRIPTS) / name;
}

bool run_plot_script(const std::filesystem::path& script, const std::vector<std::string>& args,
                     const std::filesystem::path& png) {
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr, "plot: the script %s is missing (the source tree this program was built from)\n",
                 script.c_str());
    return false;
  }
  std::vector<std::string> words = {NAVBOX_PYTHON, script.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, NAVBOX_PYTHON, nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    std::fprintf(stderr, "plot: cannot run %s (%s); the figures need python3 and matplotlib: %s\n",
                 NAVBOX_PYTHON, std::strerror(spawned), kInstallHint);
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::fprintf(stderr, "plot: waiting for %s: %s\n", NAVBOX_PYTHON, std::strerror(errno));
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    std::fprintf(stderr, "plot: %s was not found; the figures need python3 and matplotlib: %s\n",
                 NAVBOX_PYTHON, kInstallHint);
    return false;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kMatplotlibMissingStatus) {
    std::fprintf(stderr, "plot: python3-matplotlib is missing for %s: %s\n", NAVBOX_PYTHON, kInstallHint);
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "plot: %s failed (%s %d)\n", script.c_str(),
                 WIFEXITED(status) ? "exit status" : "signal",
                 WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    return false;
  }
  std::error_code ec;
  if (std::filesystem::file_size(png, ec) == 0 || ec) {
    std::fprintf(stderr, "plot: %s wrote no %s\n", script.c_str(), png.c_str());
    return false;
  }
  return true;
}

}  // namespace navbox::plots
