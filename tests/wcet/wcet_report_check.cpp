#include "tests/wcet/wcet_report_check.hpp"

#include <stdexcept>

namespace navbox::wcet {

const std::vector<std::string>& checked_steps() {
  static const std::vector<std::string> steps = {
      "strapdown",        "prediction_full",     "clone_in_prediction",      "marginalize",
      "delta_pose_update", "prf_augmentation",   "reference_switch",         "reference_switch_pose",
      "worst_cycle",       "worst_cycle_augmentation", "worst_cycle_prf_switch"};
  return steps;
}

void check_wcet_report(const nlohmann::json& report) {
  try {
    const double period = report.at("period_us").get<double>();
    if (period != 1000.0) throw std::runtime_error("period_us is " + std::to_string(period) + ", expected 1000");
    const double worst = report.at("worst_cycle_us").get<double>();
    if (!(worst > 0.0)) throw std::runtime_error("worst_cycle_us is " + std::to_string(worst));
    const nlohmann::json& steps = report.at("steps");
    for (const std::string& name : checked_steps()) {
      const nlohmann::json& step = steps.at(name);
      const double max_us = step.at("max_us").get<double>();
      const double p99_us = step.at("p99_us").get<double>();
      if (!(max_us > 0.0) || p99_us > max_us) {
        throw std::runtime_error("step '" + name + "': max_us " + std::to_string(max_us) + ", p99_us " +
                                 std::to_string(p99_us));
      }
      const nlohmann::json& instructions = step.at("instructions");
      if (!instructions.is_number() && !instructions.is_null()) {
        throw std::runtime_error("step '" + name + "': instructions is a " + std::string(instructions.type_name()));
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("incomplete navbox-wcet report: ") + e.what());
  }
}

}  // namespace navbox::wcet
