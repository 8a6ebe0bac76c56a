// navbox-bench-stereo-backends: the two backends of the FPGA-host boundary
// (the SGM matcher in this process, and navbox-stereo-accel fed through
// shared memory) driven the way the stereo daemon drives them: the pipeline
// kept full (submit pair n+1, then collect pair n), optionally at a camera
// rate. For each backend and thread count: pairs per second, latency from
// submit() to the disparity in hand (p50, p99, max), and CPU load as percent
// of one core — this process (getrusage RUSAGE_SELF: the host side, and the
// whole matcher for the cpu backend) and the accelerator process
// (/proc/<pid>/stat). Before timing, each backend's disparity is checked
// against the cpu backend's; a difference fails the run (exit status 1).
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "companion/stereo/offload/offload_sgm_backend.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace {

using namespace navbox::stereo;
using Clock = std::chrono::steady_clock;

constexpr std::int64_t kCollectTimeoutNs = 10'000'000'000;

struct Row {
  std::string backend;
  int threads = 1;
  int pairs = 0;
  double pairs_per_s = 0.0;
  double latency_p50_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;
  double host_cpu_percent = 0.0, accelerator_cpu_percent = 0.0;
  double card_match_ms_p50 = 0.0;  // offload: the accelerator's own time per pair
};

/// Nearest-rank percentile.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank =
      static_cast<std::size_t>(std::max(1.0, std::ceil(p / 100.0 * static_cast<double>(v.size()))));
  return v[std::min(rank, v.size()) - 1];
}

double self_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

/// User + system CPU time of a running process from /proc/<pid>/stat; 0 for pid ≤ 0.
double process_cpu_s(pid_t pid) {
  if (pid <= 0) return 0.0;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(line.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int index = 3; fields >> field && index <= 15; ++index) {
    if (index == 14 || index == 15) ticks += std::stod(field);  // utime, stime
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Pairs {
  std::vector<cv::Mat> left, right;
};

bool same_disparity_as_cpu(DisparityBackend& backend, const Pairs& in, int disparities,
                           const SgmOptions& options) {
  CpuSgmBackend cpu(in.left[0].cols, in.left[0].rows, disparities, options);
  cv::Mat a(in.left[0].size(), CV_16S), b(in.left[0].size(), CV_16S);
  DisparityStamp stamp;
  const RectifiedPair pair{0, 0, grey_view(in.left[0]), grey_view(in.right[0])};
  if (cpu.submit(pair) != BackendStatus::kOk ||
      cpu.collect(kCollectTimeoutNs, stamp, disparity_view(a)) != BackendStatus::kOk ||
      backend.submit(pair) != BackendStatus::kOk ||
      backend.collect(kCollectTimeoutNs, stamp, disparity_view(b)) != BackendStatus::kOk) {
    return false;
  }
  return cv::countNonZero(a != b) == 0;
}

/// Feeds `pairs` pairs with the pipeline kept full; rate_hz > 0 paces the submissions like a
/// camera.
Row run(DisparityBackend& backend, pid_t accelerator, const Pairs& in, int pairs, double rate_hz) {
  cv::Mat disparity(in.left[0].size(), CV_16S);
  const DisparityX16View out = disparity_view(disparity);
  std::vector<Clock::time_point> submitted(static_cast<std::size_t>(pairs));
  std::vector<double> latency_ms, card_ms;
  latency_ms.reserve(submitted.size());
  auto* offload = dynamic_cast<OffloadSgmBackend*>(&backend);
  const double host_cpu0 = self_cpu_s(), accelerator_cpu0 = process_cpu_s(accelerator);
  const auto t0 = Clock::now();
  int next = 0;
  for (int done = 0; done < pairs; ++done) {
    while (next < pairs && backend.in_flight() < backend.pipeline_depth()) {
      if (rate_hz > 0.0)
        std::this_thread::sleep_until(t0 + std::chrono::duration<double>(next / rate_hz));
      const auto k = static_cast<std::size_t>(next) % in.left.size();
      submitted[static_cast<std::size_t>(next)] = Clock::now();
      if (backend.submit({static_cast<std::uint64_t>(next), 0, grey_view(in.left[k]),
                          grey_view(in.right[k])}) != BackendStatus::kOk) {
        throw std::runtime_error(std::string(backend.name()) + ": submit failed");
      }
      ++next;
    }
    DisparityStamp stamp;
    if (const BackendStatus status = backend.collect(kCollectTimeoutNs, stamp, out);
        status != BackendStatus::kOk) {
      throw std::runtime_error(std::string(backend.name()) + ": " + describe(status));
    }
    latency_ms.push_back(std::chrono::duration<double, std::milli>(
                             Clock::now() - submitted[static_cast<std::size_t>(stamp.trigger_seq)])
                             .count());
    if (offload != nullptr) card_ms.push_back(offload->last_card_match_ms());
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  Row row;
  row.backend = backend.name();
  row.pairs = pairs;
  row.pairs_per_s = pairs / wall_s;
  row.latency_p50_ms = percentile(latency_ms, 50);
  row.latency_p99_ms = percentile(latency_ms, 99);
  row.latency_max_ms = percentile(latency_ms, 100);
  row.host_cpu_percent = 100.0 * (self_cpu_s() - host_cpu0) / wall_s;
  row.accelerator_cpu_percent = 100.0 * (process_cpu_s(accelerator) - accelerator_cpu0) / wall_s;
  row.card_match_ms_p50 = percentile(card_ms, 50);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "navbox-bench-stereo-backends: throughput, latency and CPU load of the cpu and offload "
      "backends"};
  int pairs = 60, width_px = 752, height_px = 480, disparities = 128;
  std::vector<int> thread_counts{1, 2};
  double rate_hz = 0.0;
  std::string accelerator_path = NAVBOX_STEREO_ACCEL_PATH, json_path;
  app.add_option("--pairs", pairs, "timed pairs per row")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--width", width_px, "image width in px (cones resized)")->capture_default_str();
  app.add_option("--height", height_px, "image height in px")->capture_default_str();
  app.add_option("--disparities", disparities, "disparity count")->capture_default_str();
  app.add_option("--threads", thread_counts, "matcher thread counts, one row per backend each")
      ->capture_default_str();
  app.add_option("--rate-hz", rate_hz,
                 "submit at this camera rate; 0: as fast as the backend takes pairs")
      ->capture_default_str();
  app.add_option("--accelerator", accelerator_path, "navbox-stereo-accel to run")
      ->capture_default_str();
  app.add_option("--json", json_path, "write the table as JSON");
  CLI11_PARSE(app, argc, argv);

  const test::ConesPair cones = test::load_cones();
  if (cones.left.empty()) {
    std::fprintf(stderr, "navbox-bench-stereo-backends: tests/data/middlebury/cones is missing\n");
    return 2;
  }
  Pairs in;  // the cones pair and its mirror image, in turn
  cv::Mat left, right, mirrored_left, mirrored_right;
  cv::resize(cones.left, left, cv::Size(width_px, height_px), 0, 0, cv::INTER_LINEAR);
  cv::resize(cones.right, right, cv::Size(width_px, height_px), 0, 0, cv::INTER_LINEAR);
  cv::flip(right, mirrored_left, 1);
  cv::flip(left, mirrored_right, 1);
  in.left = {left, mirrored_left};
  in.right = {right, mirrored_right};

  std::vector<Row> rows;
  try {
    for (const int threads : thread_counts) {
      const SgmOptions options{.threads = threads};
      for (const bool offloaded : {false, true}) {
        std::unique_ptr<DisparityBackend> backend;
        if (offloaded) {
          backend = std::make_unique<OffloadSgmBackend>(
              width_px, height_px, disparities, options,
              OffloadOptions{.accelerator_path = accelerator_path});
        } else {
          backend = std::make_unique<CpuSgmBackend>(width_px, height_px, disparities, options);
        }
        if (!same_disparity_as_cpu(*backend, in, disparities, options)) {
          std::fprintf(stderr, "navbox-bench-stereo-backends: %s differs from the cpu backend\n",
                       backend->name());
          return 1;
        }
        auto* offload = dynamic_cast<OffloadSgmBackend*>(backend.get());
        rows.push_back(run(*backend, offload != nullptr ? offload->accelerator_pid() : -1, in,
                           pairs, rate_hz));
        rows.back().threads = threads;
      }
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "navbox-bench-stereo-backends: %s\n", error.what());
    return 1;
  }

  const std::string feeding =
      rate_hz > 0.0 ? "submitted at " + std::to_string(rate_hz) + " Hz" : "pipeline kept full";
  std::printf("%dx%d px, %d disparities, %d pairs per row, %s, %u CPUs online\n", width_px,
              height_px, disparities, pairs, feeding.c_str(), std::thread::hardware_concurrency());
  std::printf("%-8s %7s %8s | %8s %8s %8s | %8s %8s %8s | %8s\n", "backend", "threads", "pairs/s",
              "lat_p50", "lat_p99", "lat_max", "host%", "accel%", "total%", "card_p50");
  nlohmann::json report = {{"width_px", width_px},       {"height_px", height_px},
                           {"disparities", disparities}, {"pairs", pairs},
                           {"rate_hz", rate_hz},         {"rows", nlohmann::json::array()}};
  for (const Row& r : rows) {
    const double total = r.host_cpu_percent + r.accelerator_cpu_percent;
    std::printf("%-8s %7d %8.2f | %8.2f %8.2f %8.2f | %8.1f %8.1f %8.1f | %8.2f\n",
                r.backend.c_str(), r.threads, r.pairs_per_s, r.latency_p50_ms, r.latency_p99_ms,
                r.latency_max_ms, r.host_cpu_percent, r.accelerator_cpu_percent, total,
                r.card_match_ms_p50);
    report["rows"].push_back(
        {{"backend", r.backend},
         {"threads", r.threads},
         {"pairs_per_s", r.pairs_per_s},
         {"latency_ms",
          {{"p50", r.latency_p50_ms}, {"p99", r.latency_p99_ms}, {"max", r.latency_max_ms}}},
         {"cpu_percent_of_one_core",
          {{"host", r.host_cpu_percent},
           {"accelerator", r.accelerator_cpu_percent},
           {"total", total}}},
         {"card_match_ms_p50", r.card_match_ms_p50}});
  }
  std::printf(
      "latency: submit() to the disparity in hand, segment filter included; card_p50: the "
      "accelerator's own time\n");
  if (!json_path.empty()) std::ofstream(json_path) << report.dump(2) << '\n';
  return 0;
}
