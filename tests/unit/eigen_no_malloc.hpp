// Eigen's run-time malloc guard for "no allocation" tests, made to count
// instead of relying on assert() (which NDEBUG removes): include this header
// FIRST in the test's translation unit, before any Eigen header, so that its
// eigen_assert is the one Eigen's headers use. Every other eigen_assert of
// that translation unit (index ranges, sizes) is counted, and so checked,
// too. NoAllocScope then forbids Eigen's malloc and counts the global
// operator new (alloc_counter.hpp) while it is alive.
#pragma once

namespace navbox::test {
inline int g_eigen_assert_failures = 0;
inline void eigen_assert_hook(bool ok) {
  if (!ok) ++g_eigen_assert_failures;
}
}  // namespace navbox::test
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ::navbox::test::eigen_assert_hook(static_cast<bool>(x))

#include <Eigen/Core>

#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::test {

/// Malloc forbidden to Eigen and allocations counted while alive.
class NoAllocScope {
 public:
  NoAllocScope() : eigen_failures_at_start_(g_eigen_assert_failures) {
    Eigen::internal::set_is_malloc_allowed(false);
  }
  NoAllocScope(const NoAllocScope&) = delete;
  NoAllocScope& operator=(const NoAllocScope&) = delete;
  ~NoAllocScope() { Eigen::internal::set_is_malloc_allowed(true); }
  [[nodiscard]] std::size_t allocations() const { return counter_.allocations(); }
  [[nodiscard]] int eigen_failures() const { return g_eigen_assert_failures - eigen_failures_at_start_; }

 private:
  executive::AllocationScope counter_;
  int eigen_failures_at_start_;
};

}  // namespace navbox::test
