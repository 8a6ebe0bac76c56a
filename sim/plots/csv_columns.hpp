// Named columns of numbers written as one CSV file: a header line of the
// names, then one row per sample (NaN written as "nan").
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace navbox::plots {

struct CsvColumn {
  std::string name;
  std::span<const double> values;
};

/// All columns must have the same length (std::invalid_argument otherwise).
/// Throws std::runtime_error naming the file when it cannot be written.
void write_csv_columns(const std::filesystem::path& path, const std::vector<CsvColumn>& columns);

}  // namespace navbox::plots
