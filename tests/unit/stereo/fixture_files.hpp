// The stereo tests' fixture files (tests/data/stereo), variations of them
// written into a temporary folder, and the shared EuRoC excerpt.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace navbox::stereo::testing {

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(NAVBOX_TEST_DATA_DIR) / "stereo" / name;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// text with the first occurrence of `from` replaced by `to` (the test fails if absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text lacks: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A fresh temporary folder, removed at destruction.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("navbox-stereo-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

/// mav0 of the shared EuRoC excerpt, or empty when the data is absent.
inline std::filesystem::path euroc_mav0() {
  const auto p = std::filesystem::path(NAVBOX_SHARED_DATA_DIR) / "euroc" / "V1_01_micro" / "mav0";
  return std::filesystem::exists(p / "cam0" / "data.csv") ? p : std::filesystem::path{};
}

}  // namespace navbox::stereo::testing
