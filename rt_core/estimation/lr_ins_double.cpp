// The one instantiation of the double-precision product filter (see the end
// of lr_ins.hpp). Each scalar type has its own translation unit: the two
// largest instantiations of the build compile side by side.
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::estimation {
template class LrIns<double>;
}  // namespace navbox::estimation
