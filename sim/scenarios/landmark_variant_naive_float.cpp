// The landmark flight with the naive float filter.
#include "sim/scenarios/dense_covariance.hpp"
#include "sim/scenarios/landmark_scenario_impl.hpp"

namespace navbox::sim {

LandmarkResult run_landmark_naive_float(const LandmarkConfig& config) {
  return detail::run_landmark<estimation::LrIns<float, reference::DenseCovariance<float, estimation::kStateCapacity, estimation::kNoiseCapacity>>>(config);
}

}  // namespace navbox::sim
