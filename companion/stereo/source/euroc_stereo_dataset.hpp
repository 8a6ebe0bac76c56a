// A recorded stereo sequence in the EuRoC / ASL layout:
//   mav0/cam0/data.csv   "#timestamp [ns],filename" then one image a line
//   mav0/cam0/data/<filename>.png, and the same for cam1
// Real recordings are untidy: rows whose image is absent, images of one
// camera with no partner. The left and right rows are paired by timestamp
// (within a tolerance), what cannot be paired is counted, never fatal, and
// the pairs are numbered 0, 1, ... in timestamp order, as the triggers of a
// live pair are.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace navbox::stereo {

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StereoPairRecord {
  std::uint64_t sequence = 0;  ///< index in timestamp order
  std::int64_t t_ns = 0;       ///< cam0's timestamp
  std::string left_path;       ///< cam0 image
  std::string right_path;      ///< cam1 image
};

/// What one camera's data.csv held.
struct EurocCameraCounts {
  std::size_t rows = 0;           ///< image rows of data.csv
  std::size_t malformed_rows = 0; ///< rows that are not "timestamp,filename"
  std::size_t missing_files = 0;  ///< rows whose image file is absent
  std::size_t unpaired = 0;       ///< images with no partner of the other camera
};

struct EurocDatasetReport {
  EurocCameraCounts cam0, cam1;
  std::size_t pairs = 0;
};

class EurocStereoDataset {
 public:
  /// dataset_dir: mav0 or the folder holding it. DatasetError when there is
  /// no cam0/data.csv or cam1/data.csv.
  explicit EurocStereoDataset(const std::string& dataset_dir, std::int64_t pairing_tolerance_ns = 1'000'000);

  [[nodiscard]] const std::vector<StereoPairRecord>& pairs() const { return pairs_; }
  [[nodiscard]] const EurocDatasetReport& report() const { return report_; }
  [[nodiscard]] const std::string& mav0_dir() const { return mav0_; }

  /// The pair's images as 8-bit grey. False with the reason when an image
  /// cannot be read or is not 8-bit grey.
  bool load(std::size_t index, cv::Mat& left, cv::Mat& right, std::string& why) const;

 private:
  std::string mav0_;
  std::vector<StereoPairRecord> pairs_;
  EurocDatasetReport report_{};
};

}  // namespace navbox::stereo
