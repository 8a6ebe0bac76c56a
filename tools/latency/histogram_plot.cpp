// cyclictest histogram parsing and the Fig. 6 style plot (see histogram_plot.hpp).
#include "histogram_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/plot/plot.hpp"

namespace navbox::latency {
namespace {

std::vector<long> numbers_after(const std::string& line, const std::string& prefix) {
  std::istringstream in(line.substr(prefix.size()));
  std::vector<long> v;
  long x = 0;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

ParsedHistogram read_histogram_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read histogram file '" + path + "'");
  ParsedHistogram h;
  std::string line;
  bool in_block = false;
  bool seen_block = false;
  int line_no = 0;
  while (std::getline(f, line)) {
    ++line_no;
    if (line.rfind("# Histogram", 0) == 0 && line.size() == 11) {
      in_block = true;
      seen_block = true;
      continue;
    }
    if (in_block && !line.empty() && line[0] != '#') {
      std::istringstream in(line);
      long bin = 0;
      if (!(in >> bin) || bin < 0) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": malformed histogram line '" + line + "'");
      }
      std::vector<std::uint64_t> row;
      unsigned long long c = 0;
      while (in >> c) row.push_back(c);
      if (row.empty()) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": histogram line without counts");
      }
      if (h.counts.empty()) h.counts.resize(row.size());
      if (row.size() != h.counts.size()) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column count changes");
      }
      for (std::size_t j = 0; j < row.size(); ++j) {
        h.counts[j].resize(static_cast<std::size_t>(bin) + 1, 0);
        h.counts[j][static_cast<std::size_t>(bin)] = row[j];
      }
      continue;
    }
    in_block = false;
    if (line.rfind("# Min Latencies:", 0) == 0) h.min_us = numbers_after(line, "# Min Latencies:");
    if (line.rfind("# Avg Latencies:", 0) == 0) h.avg_us = numbers_after(line, "# Avg Latencies:");
    if (line.rfind("# Max Latencies:", 0) == 0) h.max_us = numbers_after(line, "# Max Latencies:");
    if (line.rfind("# Histogram Overflows:", 0) == 0) {
      for (long v : numbers_after(line, "# Histogram Overflows:")) h.overflows.push_back(static_cast<std::uint64_t>(v));
    }
  }
  if (!seen_block || h.counts.empty()) {
    throw std::runtime_error("'" + path + "' holds no '# Histogram' block: run cyclictest or navbox-latency with -h US");
  }
  return h;
}

void plot_histograms(const std::vector<PlotInput>& inputs, const std::string& png_path) {
  plot::Figure figure(1400, 450 * static_cast<int>(inputs.size()) + 80, inputs.size());
  figure.title("scheduler latency histograms (cf. thesis Paper 3 Fig. 6)");
  std::size_t max_bins = 0;
  std::vector<ParsedHistogram> parsed;
  for (const auto& in : inputs) {
    parsed.push_back(read_histogram_file(in.path));
    for (const auto& t : parsed.back().counts) max_bins = std::max(max_bins, t.size());
  }
  for (std::size_t p = 0; p < inputs.size(); ++p) {
    const ParsedHistogram& h = parsed[p];
    std::vector<double> x(max_bins), y(max_bins);
    for (std::size_t i = 0; i < max_bins; ++i) {
      std::uint64_t c = 0;
      for (const auto& t : h.counts) c += i < t.size() ? t[i] : 0;
      x[i] = static_cast<double>(i);
      y[i] = std::log10(1.0 + static_cast<double>(c));
    }
    const long mn = h.min_us.empty() ? 0 : *std::min_element(h.min_us.begin(), h.min_us.end());
    const long mx = h.max_us.empty() ? 0 : *std::max_element(h.max_us.begin(), h.max_us.end());
    double avg = 0;
    for (long a : h.avg_us) avg += static_cast<double>(a);
    if (!h.avg_us.empty()) avg /= static_cast<double>(h.avg_us.size());
    std::uint64_t over = 0;
    for (auto o : h.overflows) over += o;
    const std::string label = inputs[p].label.empty() ? inputs[p].path : inputs[p].label;
    char title[256];
    std::snprintf(title, sizeof title, "%s: max/avg/min latency %ld%s/%.0f/%ld us, %zu thread(s) summed", label.c_str(),
                  mx, over > 0 ? " (out of range)" : "", avg, mn, h.counts.size());
    figure.panel(p)
        .title(title)
        .x_label("latency [us]")
        .y_label("log10(1 + samples)")
        .x_limits(0, static_cast<double>(std::max<std::size_t>(max_bins, 2) - 1))
        .legend(plot::LegendPlacement::kHidden)
        .line(x, y, {.label = label, .color = plot::palette_color(p)});
  }
  figure.save_png(png_path);
}

}  // namespace navbox::latency
