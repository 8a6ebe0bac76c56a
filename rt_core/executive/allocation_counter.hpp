// Counting replacement of the global operator new/delete, for the programs
// and tests that show a code path does not allocate (the UD covariance, the
// filter of a 24 h flight, the RT threads of navbox-rt-sim). Link the
// `navbox_alloc_counter` target: its only
// translation unit replaces every form of the global operator new/delete of
// the executable (plain, array, nothrow, aligned) with counting wrappers of
// malloc/free. Counters are per thread, so other threads (gtest, a logger)
// do not disturb a measurement.
//
//   auto big = std::make_unique<Big>();   // allocate before the scope
//   navbox::executive::AllocationScope scope;
//   big->operation();                     // no gtest assertion in here
//   EXPECT_EQ(scope.allocations(), 0u);
//
// Memory obtained with malloc directly (not through operator new) is not seen
// here; for Eigen use EIGEN_RUNTIME_NO_MALLOC as well.
#pragma once

#include <cstddef>

namespace navbox::executive {

/// Calls of any global operator new made by the calling thread so far.
[[nodiscard]] std::size_t thread_allocation_count() noexcept;
/// Calls of any global operator delete (with a non-null pointer) made by the
/// calling thread so far.
[[nodiscard]] std::size_t thread_deallocation_count() noexcept;

/// Counts the calling thread's global allocations and deallocations between
/// its construction and the calls of allocations()/deallocations().
class AllocationScope {
 public:
  AllocationScope() noexcept
      : allocations_at_start_(thread_allocation_count()),
        deallocations_at_start_(thread_deallocation_count()) {}
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  ~AllocationScope() = default;

  [[nodiscard]] std::size_t allocations() const noexcept {
    return thread_allocation_count() - allocations_at_start_;
  }
  [[nodiscard]] std::size_t deallocations() const noexcept {
    return thread_deallocation_count() - deallocations_at_start_;
  }

 private:
  std::size_t allocations_at_start_;
  std::size_t deallocations_at_start_;
};

}  // namespace navbox::executive
