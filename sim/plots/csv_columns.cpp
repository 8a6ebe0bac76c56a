#include "sim/plots/csv_columns.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace navbox::plots {

void write_csv_columns(const std::filesystem::path& path, const std::vector<CsvColumn>& columns) {
  const std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
  for (const CsvColumn& c : columns) {
    if (c.values.size() != rows) {
      throw std::invalid_argument("CSV column '" + c.name + "' has " + std::to_string(c.values.size()) +
                                  " values, the first has " + std::to_string(rows));
    }
  }
  std::ofstream file(path);
  for (std::size_t j = 0; j < columns.size(); ++j) file << (j ? "," : "") << columns[j].name;
  file << '\n';
  char number[32];
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      const double v = columns[j].values[i];
      if (std::isfinite(v)) {
        std::snprintf(number, sizeof number, "%.9g", v);
      } else {
        std::snprintf(number, sizeof number, "%s", std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
      }
      file << (j ? "," : "") << number;
    }
    file << '\n';
  }
  if (!file) throw std::runtime_error("cannot write " + path.string() + " (does its folder exist?)");
}

}  // namespace navbox::plots
