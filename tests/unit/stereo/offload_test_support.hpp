// Helpers of the offload backend's tests: the accelerator program of this
// build, pairs and disparities as cv::Mat, the CPU backend's disparity of a
// pair, the state of a process and of a shared-memory name.
#pragma once

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "companion/stereo/grey_image_file.hpp"
#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "companion/stereo/offload/offload_sgm_backend.hpp"

namespace navbox::stereo::test {

inline OffloadOptions accelerator_of_this_build() {
  OffloadOptions options;
  options.accelerator_path = NAVBOX_STEREO_ACCEL_PATH;
  return options;
}

inline RectifiedPair pair_of(const cv::Mat& left, const cv::Mat& right, std::uint64_t trigger_seq) {
  return {trigger_seq, static_cast<std::int64_t>(trigger_seq) * 50'000'000, grey_view(left),
          grey_view(right)};
}

inline cv::Mat disparity_image(const cv::Mat& like) {
  return cv::Mat(like.rows, like.cols, CV_16S, cv::Scalar(7));
}

/// The in-process backend's disparity of one pair (segment filter included).
inline cv::Mat cpu_disparity(const cv::Mat& left, const cv::Mat& right, int disparities,
                             const SgmOptions& options) {
  CpuSgmBackend cpu(left.cols, left.rows, disparities, options);
  cv::Mat d = disparity_image(left);
  DisparityStamp stamp;
  if (cpu.submit(pair_of(left, right, 1)) != BackendStatus::kOk ||
      cpu.collect(1'000'000'000, stamp, disparity_view(d)) != BackendStatus::kOk) {
    return {};
  }
  return d;
}

inline int pixels_differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  return cv::countNonZero(a != b);
}

inline int valid_pixels(const cv::Mat& disparity_x16) {
  return cv::countNonZero(disparity_x16 != kInvalidDisparityX16);
}

/// Whether the process has ended (gone or a zombie nobody has reaped yet).
inline bool process_ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] == 'Z' ||
         line[close + 2] == 'X';
}

inline bool wait_until_ended(pid_t pid, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!process_ended(pid)) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

/// Whether a POSIX shared-memory object of that name ("/name") exists.
inline bool shared_memory_exists(const std::string& name) {
  struct stat info {};
  return ::stat(("/dev/shm" + name).c_str(), &info) == 0;
}

}  // namespace navbox::stereo::test
