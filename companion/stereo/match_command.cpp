#include "companion/stereo/match_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "companion/stereo/grey_image_file.hpp"
#include "companion/stereo/pfm_io.hpp"
#include "companion/stereo/sgm/disparity_conversion.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"

namespace navbox::stereo {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "navbox-stereo match: %s\n", message.c_str());
  return 2;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

CLI::App* add_match_command(CLI::App& app, MatchCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "match", "Disparity of the left view of a rectified stereo pair (SGM, Census 9x7, 8 paths)");
  cmd->add_option("LEFT", o.left_path, "left image (PNG, PGM, ...; colour is converted to grey)")->required();
  cmd->add_option("RIGHT", o.right_path, "right image, same size as LEFT")->required();
  cmd->add_option("--disparities", o.disparities, "disparity count, a multiple of 16 (16..256)")
      ->capture_default_str();
  cmd->add_option("--out", o.out_path, "write the disparity as PFM (float px, invalid = inf, Middlebury)");
  cmd->add_option("--repeat", o.repeat, "match the pair this many times and time it")->capture_default_str();
  cmd->add_option("--json", o.json_path, "write the timings (median, min, per stage) as JSON");
  cmd->add_option("--threads", o.sgm.threads, "threads of the matcher's pool")->capture_default_str();
  cmd->add_option("--simd", o.simd, "kernel path: auto, avx2, sse2, neon or scalar")->capture_default_str();
  cmd->add_option("--p1", o.sgm.p1, "penalty of a 1 px disparity step")->capture_default_str();
  cmd->add_option("--p2", o.sgm.p2_base,
                  "penalty of a larger step at a flat image; used as max(P1+1, P2/(|dI|+1))")
      ->capture_default_str();
  cmd->add_option("--uniqueness", o.sgm.uniqueness_percent, "winner-takes-all uniqueness margin in %")
      ->capture_default_str();
  cmd->add_option("--lr-max-diff", o.sgm.lr_max_diff_px, "left-right check tolerance in px (-1: off)")
      ->capture_default_str();
  cmd->add_option("--segment-min-size", o.sgm.segment_min_size_px,
                  "segments smaller than this many px become invalid (0: off)")
      ->capture_default_str();
  cmd->add_flag("--no-subpixel", o.no_subpixel, "integer disparities only");
  return cmd;
}

int run_match_command(MatchCommandOptions o) {
  const auto simd = parse_simd_path(o.simd);
  if (!simd) return fail("--simd " + o.simd + " is not a path: use auto, avx2, sse2, neon or scalar");
  o.sgm.simd = *simd;
  o.sgm.subpixel = !o.no_subpixel;
  if (o.repeat < 1) return fail("--repeat must be 1 or more");
  if (o.out_path.empty() && o.json_path.empty()) return fail("nothing to write: give --out D.pfm and/or --json FILE");

  cv::Mat left, right;
  if (std::string e = read_grey_image(o.left_path, left); !e.empty()) return fail(e);
  if (std::string e = read_grey_image(o.right_path, right); !e.empty()) return fail(e);
  if (left.size() != right.size()) {
    return fail("LEFT is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " px but RIGHT is " +
                std::to_string(right.cols) + "x" + std::to_string(right.rows) + ": give a rectified pair of one size");
  }
  if (std::string e = check_sgm_setup(left.cols, left.rows, o.disparities, o.sgm); !e.empty()) return fail(e);

  SgmMatcher sgm(left.cols, left.rows, o.disparities, o.sgm);
  cv::Mat d16(left.rows, left.cols, CV_16S);
  const DisparityX16View out = disparity_view(d16);
  std::vector<double> total, census, cost, aggregation, wta_lr, segment;
  for (int i = 0; i < o.repeat; ++i) {
    if (sgm.match(grey_view(left), grey_view(right), out) != MatchStatus::kOk) {
      return fail(describe(MatchStatus::kSizeMismatch));
    }
    const SgmStageTimes& t = sgm.last_stage_times();
    total.push_back(t.total_ms);
    census.push_back(t.census_ms);
    cost.push_back(t.cost_ms);
    aggregation.push_back(t.aggregation_ms);
    wta_lr.push_back(t.wta_lr_ms);
    segment.push_back(t.segment_ms);
  }

  FloatImage disparity{left.cols, left.rows, std::vector<float>(static_cast<std::size_t>(left.total()))};
  disparity_x16_to_float(out, disparity.pixels.data(), left.cols);
  const auto valid = std::count_if(disparity.pixels.begin(), disparity.pixels.end(),
                                   [](float v) { return std::isfinite(v); });
  const double density = 100.0 * static_cast<double>(valid) / static_cast<double>(disparity.pixels.size());
  if (!o.out_path.empty()) {
    if (std::string e = write_pfm(o.out_path, disparity); !e.empty()) return fail(e);
  }
  std::printf("%dx%d px, %d disparities, %s, %d threads: median %.2f ms, min %.2f ms over %d, density %.1f %%\n",
              left.cols, left.rows, o.disparities, std::string(simd_path_name(sgm.simd_path())).c_str(),
              sgm.threads(), median(total), *std::min_element(total.begin(), total.end()), o.repeat, density);
  if (!o.json_path.empty()) {
    const nlohmann::json report = {
        {"left", o.left_path},
        {"right", o.right_path},
        {"width_px", left.cols},
        {"height_px", left.rows},
        {"disparities", o.disparities},
        {"repeat", o.repeat},
        {"threads", sgm.threads()},
        {"backend", "navbox_sgm_8_paths"},
        {"simd", simd_path_name(sgm.simd_path())},
        {"ms_median", median(total)},
        {"ms_min", *std::min_element(total.begin(), total.end())},
        {"stages_ms_median",
         {{"census", median(census)},
          {"cost", median(cost)},
          {"aggregation", median(aggregation)},
          {"wta_lr_check", median(wta_lr)},
          {"segment_filter", median(segment)}}},
        {"density_percent", density}};
    std::ofstream f(o.json_path);
    f << report.dump(2) << '\n';
    if (!f) return fail("cannot write " + o.json_path);
  }
  return 0;
}

}  // namespace navbox::stereo
