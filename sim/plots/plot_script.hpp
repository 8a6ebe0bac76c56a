// Drawing a report's figure: `python3 SCRIPT ARGS...` with one of the
// matplotlib scripts, found in the source tree the program was built from;
// python3 is the build's NAVBOX_PYTHON (CMake cache, by default Debian's
// /usr/bin/python3 where there is one).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace navbox::plots {

/// A script of sim/plots (e.g. "plot_flight.py"), by its path at build time.
std::filesystem::path report_script(std::string_view name);

/// Runs `NAVBOX_PYTHON script args...` and waits. Returns true when it exited 0 and
/// `png` exists and is not empty; otherwise prints to stderr why (python3 or
/// python3-matplotlib missing and how to install them, the script's status)
/// and returns false.
bool run_plot_script(const std::filesystem::path& script, const std::vector<std::string>& args,
                     const std::filesystem::path& png);

/// The exit status of a program whose --plot figure could not be drawn.
inline constexpr int kPlotFailedStatus = 2;

}  // namespace navbox::plots
