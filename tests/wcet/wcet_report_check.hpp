// The check of a navbox-wcet JSON report that the smoke test applies: the
// period, the worst cycle, and every step with its figures. A missing key is
// a failure, never a default.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace navbox::wcet {

/// The steps every report must hold.
const std::vector<std::string>& checked_steps();

/// Throws std::runtime_error saying what is missing or wrong: period_us must
/// be 1000, worst_cycle_us > 0, and each checked step must have max_us > 0,
/// p99_us <= max_us and instructions (a number, or null when not counted).
void check_wcet_report(const nlohmann::json& report);

}  // namespace navbox::wcet
