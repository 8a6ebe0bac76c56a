// SimulatedQuadrotor::step() does not touch the heap, through every phase
// (flight in gusty turbulent wind, touchdown, rest, lift-off) and bad input:
// counted both at the global operator new (alloc_counter) and at malloc
// itself (this executable links with -Wl,--wrap=malloc/calloc/realloc, which
// catches Eigen's own aligned_malloc in the statically linked libraries too).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "sim/vehicle/simulated_quadrotor.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "vehicle_test_util.hpp"

namespace {
// Atomics: GCC assumes a call to malloc changes no program-visible memory and
// would otherwise fold the reads around it.
thread_local std::atomic<bool> t_counting{false};
thread_local std::atomic<std::size_t> t_mallocs{0};
}  // namespace

extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t n, std::size_t size);
void* __real_realloc(void* p, std::size_t size);
void* __wrap_malloc(std::size_t size) {
  if (t_counting) ++t_mallocs;
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t n, std::size_t size) {
  if (t_counting) ++t_mallocs;
  return __real_calloc(n, size);
}
void* __wrap_realloc(void* p, std::size_t size) {
  if (t_counting) ++t_mallocs;
  return __real_realloc(p, size);
}
}

namespace navbox::sim {
namespace {

using test::command;

class MallocScope {
 public:
  MallocScope() : start_(t_mallocs) { t_counting = true; }
  MallocScope(const MallocScope&) = delete;
  MallocScope& operator=(const MallocScope&) = delete;
  ~MallocScope() { t_counting = false; }
  [[nodiscard]] std::size_t count() const { return t_mallocs - start_; }

 private:
  std::size_t start_;
};

TEST(NoAllocation, TheMallocCounterSeesAllocations) {
  MallocScope scope;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(scope.count(), 1u);
}

TEST(NoAllocation, StepThroughEveryPhase) {
  SimulatedQuadrotorOptions o;  // noisy autopilot IMU
  o.wind = WindOptions::gusty_outdoor();
  o.wind.gusts.mean_interval_s = 0.5;
  SimulatedQuadrotor q(o, 2);
  const test::TruthHoverHold hold(q.parameters(), Eigen::Vector3d(0.0, 0.0, 2.0));
  const double nan = std::nan("");
  double sink = 0.0;
  std::size_t operator_news = 0, mallocs = 0;
  {
    navbox::executive::AllocationScope news;
    MallocScope malloc_scope;
    for (int k = 0; k < 9'000; ++k) {
      const double t = 1e-3 * k;
      control::AttitudeThrustCommand c = hold(q.state());
      if (t > 5.0) c = command(0.0, 0.0, 0.0, 0.35);  // down, touchdown, rest
      if (t > 8.0) c = command(0.0, 0.0, 0.0, 0.6);   // lift-off
      if (k % 997 == 0) c.roll_rad = nan;
      if (k == 2'000) q.set_external_force_nav(Eigen::Vector3d(3.4, 0.0, 0.0));
      sink += q.step(c).p_nav_body_m.z();
    }
    operator_news = news.allocations();
    mallocs = malloc_scope.count();
  }
  EXPECT_EQ(operator_news, 0u);
  EXPECT_EQ(mallocs, 0u);
  EXPECT_GE(q.touchdowns(), 1u);
  EXPECT_GE(q.lift_offs(), 2u);  // the take-off and the one after the rest
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace navbox::sim
