// The landmark flight with the ud float filter.
#include "sim/scenarios/landmark_scenario_impl.hpp"

namespace navbox::sim {

LandmarkResult run_landmark_ud_float(const LandmarkConfig& config) {
  return detail::run_landmark<estimation::LrIns<float>>(config);
}

}  // namespace navbox::sim
