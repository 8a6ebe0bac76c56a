// The files behind a report's --plot FILE.png: the report JSON (the --json
// file, or FILE.json beside the PNG without one), the CSV series beside it,
// named in the report's "plot" object, and the script that draws them.
#pragma once

#include <filesystem>
#include <string>

#include "sim/scenarios/json_report.hpp"

namespace navbox::sim {

struct ReportFigure {
  std::filesystem::path png, json;
  /// JSON path with `.json` replaced by `suffix` (e.g. "_series.csv").
  [[nodiscard]] std::filesystem::path beside_json(const std::string& suffix) const;
};

ReportFigure report_figure(const std::string& json_path, const std::string& png_path);

/// Saves `report` to figure.json and runs `python3 sim/plots/<script> JSON PNG`.
/// Returns the program's exit status for the figure: 0, or
/// plots::kPlotFailedStatus with the reason on stderr.
int draw_report_figure(const char* script, const JsonReport& report, const ReportFigure& figure);

}  // namespace navbox::sim
