// cyclictest histogram parsing and the data of the Fig. 6 style plot (see histogram_plot.hpp).
#include "histogram_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "sim/plots/csv_columns.hpp"
#include "sim/plots/plot_script.hpp"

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

bool plot_histograms(const std::vector<PlotInput>& inputs, const std::string& png_path) {
  std::size_t max_bins = 2;
  std::vector<ParsedHistogram> parsed;
  for (const auto& in : inputs) {
    parsed.push_back(read_histogram_file(in.path));
    for (const auto& t : parsed.back().counts) max_bins = std::max(max_bins, t.size());
  }
  std::vector<std::vector<double>> summed(inputs.size(), std::vector<double>(max_bins, 0.0));
  std::vector<double> latency_us(max_bins);
  for (std::size_t i = 0; i < max_bins; ++i) latency_us[i] = static_cast<double>(i);
  nlohmann::ordered_json histograms = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < inputs.size(); ++p) {
    const ParsedHistogram& h = parsed[p];
    for (const auto& t : h.counts) {
      for (std::size_t i = 0; i < t.size(); ++i) summed[p][i] += static_cast<double>(t[i]);
    }
    std::uint64_t over = 0;
    for (auto o : h.overflows) over += o;
    histograms.push_back({{"label", inputs[p].label.empty() ? inputs[p].path : inputs[p].label},
                          {"file", inputs[p].path},
                          {"column", "count_" + std::to_string(p)},
                          {"threads", h.counts.size()},
                          {"min_us", h.min_us},
                          {"avg_us", h.avg_us},
                          {"max_us", h.max_us},
                          {"overflows", over}});
  }
  std::vector<plots::CsvColumn> columns = {{"latency_us", latency_us}};
  for (std::size_t p = 0; p < inputs.size(); ++p) columns.push_back({"count_" + std::to_string(p), summed[p]});
  const std::filesystem::path png(png_path);
  const std::string stem = std::filesystem::path(png).replace_extension().string();
  const std::filesystem::path csv = stem + "_histograms.csv", json = stem + "_histograms.json";
  plots::write_csv_columns(csv, columns);
  const nlohmann::ordered_json report = {{"histograms_csv", csv.filename().string()}, {"histograms", histograms}};
  std::ofstream out(json);
  out << report.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + json.string() + " (does its folder exist?)");
  out.close();
  return plots::run_plot_script(NAVBOX_LATENCY_PLOT_SCRIPT, {json.string(), png.string()}, png);
}

}  // namespace navbox::latency
