// navbox-bench-stereo: the SGM matcher against OpenCV 4.6 StereoSGBM's three
// modes on the same 752×480 pair (the cones pair of tests/data upscaled, or
// --left/--right), 128 disparities, the same threads, in one run. Prints a
// table of the median and minimum times per pair and navbox's per-stage
// medians; --json FILE writes them. A timing table, not a test.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "tests/unit/stereo/opencv_sgbm_reference.hpp"
#include "tests/unit/stereo/stereo_test_images.hpp"

namespace {

using namespace navbox::stereo;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct Row {
  std::string name;
  int threads = 1;
  std::vector<double> ms;
  SgmStageTimes stages;  // medians (navbox rows)
  bool navbox = false;
};

Row time_navbox(const std::string& name, const cv::Mat& l, const cv::Mat& r, int disparities, SimdPath path,
                int threads, int repeat) {
  SgmMatcher sgm(l.cols, l.rows, disparities, {.threads = threads, .simd = path});
  cv::Mat d(l.rows, l.cols, CV_16S);
  const DisparityX16View out = disparity_view(d);
  Row row{name, threads, {}, {}, true};
  std::vector<double> census, cost, agg, wta, seg;
  sgm.match(grey_view(l), grey_view(r), out);  // warm-up
  for (int i = 0; i < repeat; ++i) {
    sgm.match(grey_view(l), grey_view(r), out);
    const SgmStageTimes& t = sgm.last_stage_times();
    row.ms.push_back(t.total_ms);
    census.push_back(t.census_ms);
    cost.push_back(t.cost_ms);
    agg.push_back(t.aggregation_ms);
    wta.push_back(t.wta_lr_ms);
    seg.push_back(t.segment_ms);
  }
  row.stages = {median(census), median(cost), median(agg), median(wta), median(seg), median(row.ms)};
  return row;
}

Row time_opencv(const test::OpencvMode& m, const cv::Mat& l, const cv::Mat& r, int disparities, int threads,
                int repeat) {
  cv::setNumThreads(threads);
  auto sgbm = test::make_opencv_sgbm(disparities, m.mode);
  cv::Mat d;
  sgbm->compute(l, r, d);  // warm-up
  Row row{m.name, threads, {}, {}, false};
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    sgbm->compute(l, r, d);
    row.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"navbox-bench-stereo: SGM timings beside OpenCV StereoSGBM"};
  std::string left_path, right_path, json_path;
  int repeat = 10, disparities = 128, threads = 2;
  bool with_scalar = false;
  app.add_option("--left", left_path, "left image (default: tests/data cones upscaled to 752x480)");
  app.add_option("--right", right_path, "right image");
  app.add_option("--repeat", repeat, "timed pairs per row")->capture_default_str();
  app.add_option("--disparities", disparities, "disparity count")->capture_default_str();
  app.add_option("--threads", threads, "threads of every multi-threaded row")->capture_default_str();
  app.add_flag("--scalar", with_scalar, "add the scalar reference row (slow)");
  app.add_option("--json", json_path, "write the table as JSON");
  CLI11_PARSE(app, argc, argv);

  cv::Mat left, right;
  if (left_path.empty()) {
    const test::ConesPair cones = test::load_cones();
    if (cones.left.empty()) {
      std::fprintf(stderr, "navbox-bench-stereo: tests/data/middlebury/cones is missing\n");
      return 2;
    }
    cv::resize(cones.left, left, cv::Size(752, 480), 0, 0, cv::INTER_LINEAR);
    cv::resize(cones.right, right, cv::Size(752, 480), 0, 0, cv::INTER_LINEAR);
  } else if (!read_grey_image(left_path, left).empty() || !read_grey_image(right_path, right).empty() ||
             left.size() != right.size()) {
    std::fprintf(stderr, "navbox-bench-stereo: give a readable --left and --right of one size\n");
    return 2;
  }

  std::vector<Row> rows;
  const SimdPath best = resolve_simd_path(SimdPath::kAuto);
  const std::string best_name(simd_path_name(best));
  rows.push_back(time_navbox("navbox_" + best_name, left, right, disparities, best, 1, repeat));
  if (threads > 1) rows.push_back(time_navbox("navbox_" + best_name, left, right, disparities, best, threads, repeat));
  if (best != SimdPath::kSse2 && simd_path_available(SimdPath::kSse2)) {
    rows.push_back(time_navbox("navbox_sse2", left, right, disparities, SimdPath::kSse2, 1, repeat));
    if (threads > 1) rows.push_back(time_navbox("navbox_sse2", left, right, disparities, SimdPath::kSse2, threads, repeat));
  }
  if (with_scalar) {
    rows.push_back(time_navbox("navbox_scalar", left, right, disparities, SimdPath::kScalar, threads,
                               std::max(1, repeat / 5)));
  }
  for (const auto& m : test::kOpencvModes) rows.push_back(time_opencv(m, left, right, disparities, threads, repeat));

  std::printf("%dx%d px, %d disparities, median of %d pairs\n", left.cols, left.rows, disparities, repeat);
  std::printf("%-16s %7s %9s %9s | %8s %8s %8s %8s %8s\n", "matcher", "threads", "ms_med", "ms_min", "census",
              "cost", "aggreg", "wta+lr", "segment");
  nlohmann::json report = {{"width_px", left.cols}, {"height_px", left.rows}, {"disparities", disparities},
                           {"repeat", repeat}, {"rows", nlohmann::json::array()}};
  for (const Row& row : rows) {
    const double med = median(row.ms);
    const double mn = *std::min_element(row.ms.begin(), row.ms.end());
    nlohmann::json j = {{"matcher", row.name}, {"threads", row.threads}, {"ms_median", med}, {"ms_min", mn}};
    if (row.navbox) {
      const SgmStageTimes& s = row.stages;
      std::printf("%-16s %7d %9.2f %9.2f | %8.2f %8.2f %8.2f %8.2f %8.2f\n", row.name.c_str(), row.threads, med, mn,
                  s.census_ms, s.cost_ms, s.aggregation_ms, s.wta_lr_ms, s.segment_ms);
      j["stages_ms_median"] = {{"census", s.census_ms}, {"cost", s.cost_ms}, {"aggregation", s.aggregation_ms},
                               {"wta_lr_check", s.wta_lr_ms}, {"segment_filter", s.segment_ms}};
    } else {
      std::printf("%-16s %7d %9.2f %9.2f |\n", row.name.c_str(), row.threads, med, mn);
    }
    report["rows"].push_back(j);
  }
  if (!json_path.empty()) std::ofstream(json_path) << report.dump(2) << '\n';
  return 0;
}
