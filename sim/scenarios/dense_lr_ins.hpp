// The LR-INS on the naive dense-P covariance (dense_covariance.hpp): the
// reference the filter tests compare the UD filter with, and the "naive"
// variant of the precision experiment. Compiled once per scalar type
// (dense_lr_ins_double.cpp, dense_lr_ins_float.cpp, library
// navbox_dense_lr_ins), like the product filters in navbox_lr_ins.
#pragma once

#include "rt_core/estimation/lr_ins.hpp"
#include "sim/scenarios/dense_covariance.hpp"

namespace navbox::reference {

template <typename S>
using DenseLrIns = estimation::LrIns<
    S, DenseCovariance<S, estimation::kStateCapacity, estimation::kNoiseCapacity>>;

}  // namespace navbox::reference

namespace navbox::estimation {
extern template class LrIns<double, reference::DenseCovariance<double, kStateCapacity, kNoiseCapacity>>;
extern template class LrIns<float, reference::DenseCovariance<float, kStateCapacity, kNoiseCapacity>>;
}  // namespace navbox::estimation
