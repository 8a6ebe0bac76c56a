// Reading the -h histogram block that cyclictest and navbox-latency both
// print, and drawing one or more of them as a PNG in the manner of the
// thesis' Fig. 6 (latency in µs against the sample count on a log scale)
// with matplotlib.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "latency_options.hpp"

namespace navbox::latency {

struct ParsedHistogram {
  std::vector<std::vector<std::uint64_t>> counts;  ///< [thread][µs]
  std::vector<long> min_us, avg_us, max_us;        ///< per thread, from the "# ... Latencies:" lines
  std::vector<std::uint64_t> overflows;            ///< per thread
};

/// Parses the block from `path`; throws std::runtime_error naming the file and
/// the line when it holds no "# Histogram" block or a malformed line.
ParsedHistogram read_histogram_file(const std::string& path);

/// Writes the inputs (all threads of a file summed, one column each) to
/// FILE_histograms.csv and their figures to FILE_histograms.json beside
/// `png_path` (FILE.png) and draws one
/// panel per input with tools/latency/plot_latency.py (python3-matplotlib).
/// Throws std::runtime_error on unreadable input or unwritable data; returns
/// false, with the reason on stderr, when the figure could not be drawn.
bool plot_histograms(const std::vector<PlotInput>& inputs, const std::string& png_path);

}  // namespace navbox::latency
