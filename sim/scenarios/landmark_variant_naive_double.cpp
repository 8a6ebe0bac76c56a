// The landmark flight with the naive double filter.
#include "sim/scenarios/dense_covariance.hpp"
#include "sim/scenarios/landmark_scenario_impl.hpp"

namespace navbox::sim {

LandmarkResult run_landmark_naive_double(const LandmarkConfig& config) {
  return detail::run_landmark<estimation::LrIns<double, reference::DenseCovariance<double, estimation::kStateCapacity, estimation::kNoiseCapacity>>>(config);
}

}  // namespace navbox::sim
