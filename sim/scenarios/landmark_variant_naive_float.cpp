// The landmark flight with the naive float filter.
#include "sim/scenarios/dense_lr_ins.hpp"
#include "sim/scenarios/landmark_scenario_impl.hpp"

namespace navbox::sim {

LandmarkResult run_landmark_naive_float(const LandmarkConfig& config) {
  return detail::run_landmark<reference::DenseLrIns<float>>(config);
}

}  // namespace navbox::sim
