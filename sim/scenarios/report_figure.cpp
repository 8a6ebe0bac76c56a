#include "sim/scenarios/report_figure.hpp"

#include "sim/plots/plot_script.hpp"

namespace navbox::sim {

std::filesystem::path ReportFigure::beside_json(const std::string& suffix) const {
  std::filesystem::path p = json;
  p.replace_extension();
  return p.string() + suffix;
}

ReportFigure report_figure(const std::string& json_path, const std::string& png_path) {
  ReportFigure f;
  f.png = png_path;
  f.json = json_path.empty() ? std::filesystem::path(png_path).replace_extension(".json")
                             : std::filesystem::path(json_path);
  return f;
}

int draw_report_figure(const char* script, const JsonReport& report, const ReportFigure& figure) {
  save_json_report(report, figure.json.string());
  if (!plots::run_plot_script(plots::report_script(script), {figure.json.string(), figure.png.string()},
                              figure.png)) {
    return plots::kPlotFailedStatus;
  }
  return 0;
}

}  // namespace navbox::sim
