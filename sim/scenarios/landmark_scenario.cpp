#include "sim/scenarios/landmark_scenario.hpp"

namespace navbox::sim {

const char* variant_name(FilterVariant v) {
  switch (v) {
    case FilterVariant::kUdFloat: return "ud_float";
    case FilterVariant::kUdDouble: return "ud_double";
    case FilterVariant::kNaiveFloat: return "naive_float";
    case FilterVariant::kNaiveDouble: return "naive_double";
  }
  return "?";
}

LandmarkResult run_landmark_flight(const LandmarkConfig& config, FilterVariant variant) {
  switch (variant) {
    case FilterVariant::kUdFloat: return run_landmark_ud_float(config);
    case FilterVariant::kUdDouble: return run_landmark_ud_double(config);
    case FilterVariant::kNaiveFloat: return run_landmark_naive_float(config);
    case FilterVariant::kNaiveDouble: return run_landmark_naive_double(config);
  }
  return {};
}

}  // namespace navbox::sim
