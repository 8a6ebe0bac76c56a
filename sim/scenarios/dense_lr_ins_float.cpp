// The one instantiation of the single-precision dense reference filter.
#include "sim/scenarios/dense_lr_ins.hpp"

namespace navbox::estimation {
template class LrIns<float, reference::DenseCovariance<float, kStateCapacity, kNoiseCapacity>>;
}  // namespace navbox::estimation
