// EurocStereoDataset: see euroc_stereo_dataset.hpp.
#include "companion/stereo/source/euroc_stereo_dataset.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace navbox::stereo {
namespace {

namespace fs = std::filesystem;

struct Row {
  std::int64_t t_ns;
  std::string path;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// The rows of camN/data.csv whose image exists, sorted by timestamp.
std::vector<Row> read_camera(const fs::path& cam_dir, EurocCameraCounts& counts) {
  const fs::path csv = cam_dir / "data.csv";
  std::ifstream in(csv);
  if (!in) throw DatasetError("no " + csv.string() + ": not an EuRoC / ASL dataset folder (mav0/camN/data.csv)");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    ++counts.rows;
    const auto comma = line.find(',');
    std::int64_t t = 0;
    const std::string stamp = trim(line.substr(0, comma));
    const auto [end, ec] = std::from_chars(stamp.data(), stamp.data() + stamp.size(), t);
    const std::string file = comma == std::string::npos ? std::string{} : trim(line.substr(comma + 1));
    if (ec != std::errc{} || end != stamp.data() + stamp.size() || file.empty()) {
      ++counts.malformed_rows;
      continue;
    }
    const fs::path image = cam_dir / "data" / file;
    if (!fs::is_regular_file(image)) {
      ++counts.missing_files;
      continue;
    }
    rows.push_back({t, image.string()});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.t_ns < b.t_ns; });
  return rows;
}

}  // namespace

EurocStereoDataset::EurocStereoDataset(const std::string& dataset_dir, std::int64_t pairing_tolerance_ns) {
  fs::path mav0 = dataset_dir;
  if (!fs::exists(mav0 / "cam0") && fs::exists(mav0 / "mav0")) mav0 /= "mav0";
  mav0_ = mav0.string();
  const std::vector<Row> left = read_camera(mav0 / "cam0", report_.cam0);
  const std::vector<Row> right = read_camera(mav0 / "cam1", report_.cam1);

  std::size_t i = 0, j = 0;
  while (i < left.size() && j < right.size()) {
    const std::int64_t dt = left[i].t_ns - right[j].t_ns;
    if (std::abs(dt) <= pairing_tolerance_ns) {
      pairs_.push_back({pairs_.size(), left[i].t_ns, left[i].path, right[j].path});
      ++i;
      ++j;
    } else if (dt < 0) {
      ++report_.cam0.unpaired;
      ++i;
    } else {
      ++report_.cam1.unpaired;
      ++j;
    }
  }
  report_.cam0.unpaired += left.size() - i;
  report_.cam1.unpaired += right.size() - j;
  report_.pairs = pairs_.size();
}

bool EurocStereoDataset::load(std::size_t index, cv::Mat& left, cv::Mat& right, std::string& why) const {
  if (index >= pairs_.size()) {
    why = "pair " + std::to_string(index) + " of " + std::to_string(pairs_.size());
    return false;
  }
  const StereoPairRecord& p = pairs_[index];
  for (auto [path, image] : {std::pair{&p.left_path, &left}, std::pair{&p.right_path, &right}}) {
    *image = cv::imread(*path, cv::IMREAD_UNCHANGED);
    if (image->empty()) {
      why = *path + ": cannot be read as an image";
      return false;
    }
    if (image->type() != CV_8UC1) {
      why = *path + ": not an 8-bit grey image";
      return false;
    }
  }
  return true;
}

}  // namespace navbox::stereo
