// The one instantiation of the double-precision dense reference filter.
#include "sim/scenarios/dense_lr_ins.hpp"

namespace navbox::estimation {
template class LrIns<double, reference::DenseCovariance<double, kStateCapacity, kNoiseCapacity>>;
}  // namespace navbox::estimation
