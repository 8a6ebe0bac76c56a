// A fixed-capacity series of the most recent measurements (a ring): add()
// never allocates, so the daemon's loop can record every frame's timings
// after start-up. Percentiles are taken at report time (they allocate).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace navbox::stereo {

class SampleSeries {
 public:
  explicit SampleSeries(std::size_t capacity) : values_(capacity > 0 ? capacity : 1) {}

  void add(double v) {
    values_[next_] = v;
    next_ = (next_ + 1) % values_.size();
    if (size_ < values_.size()) ++size_;
    max_ = total_ == 0 ? v : std::max(max_, v);
    ++total_;
  }

  [[nodiscard]] std::size_t size() const { return size_; }
  /// Every value ever added (the ring keeps the last size() of them).
  [[nodiscard]] std::size_t total() const { return total_; }
  /// The newest value (0 when none).
  [[nodiscard]] double last() const {
    return size_ == 0 ? 0.0 : values_[(next_ + values_.size() - 1) % values_.size()];
  }
  /// Largest value ever added (0 when none).
  [[nodiscard]] double max() const { return max_; }

  /// The kept values, oldest first.
  [[nodiscard]] std::vector<double> values() const {
    std::vector<double> out;
    out.reserve(size_);
    const std::size_t first = size_ < values_.size() ? 0 : next_;
    for (std::size_t i = 0; i < size_; ++i) out.push_back(values_[(first + i) % values_.size()]);
    return out;
  }

  /// Nearest-rank percentile (0..100) of the kept values; 0 when empty.
  [[nodiscard]] double percentile(double p) const {
    std::vector<double> v = values();
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * double(v.size() - 1);
    return v[static_cast<std::size_t>(rank + 0.5)];
  }

 private:
  std::vector<double> values_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
  std::size_t total_ = 0;
  double max_ = 0.0;
};

}  // namespace navbox::stereo
