// The landmark flight with the ud double filter.
#include "sim/scenarios/landmark_scenario_impl.hpp"

namespace navbox::sim {

LandmarkResult run_landmark_ud_double(const LandmarkConfig& config) {
  return detail::run_landmark<estimation::LrIns<double>>(config);
}

}  // namespace navbox::sim
