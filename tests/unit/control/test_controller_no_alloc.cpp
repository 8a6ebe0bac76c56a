// The control thread's period does not allocate: every operation of the
// position controller and of the reference generator (paths at full
// capacity, hold, landing, reference switch, refusals, bad input), with the
// counting global operator new (alloc_counter) and Eigen's run-time malloc
// guard (EIGEN_RUNTIME_NO_MALLOC, its assert made active in release builds)
// both silent. The library's own translation units use fixed-size Eigen types
// only, which never reach Eigen's malloc.

// First, before any Eigen header: the counting malloc guard.
#include "tests/unit/eigen_no_malloc.hpp"
// Then the rest.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "rt_core/control/position_controller.hpp"
#include "rt_core/control/reference_generator.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control {
namespace {

using test::NoAllocScope;

TEST(ControllerNoAlloc, EigenMallocGuardIsLiveHere) {
  int eigen_failures = 0;
  {
    NoAllocScope scope;
    Eigen::MatrixXd m(6, 6);  // heap: must be seen by the guard
    m.setZero();
    eigen_failures = scope.eigen_failures();
  }
  EXPECT_GE(eigen_failures, 1);
}

TEST(ControllerNoAlloc, ControlPeriodAllocatesNothing) {
  // Everything that may allocate happens here, before the scope.
  PositionController controller(VehicleParameters{}, PositionControllerGains{});
  ReferenceGenerator generator;
  std::array<Waypoint, ReferenceGenerator::kMaxWaypoints> path{};
  for (std::size_t i = 0; i < path.size(); ++i) {
    path[i].p_nav_m = Eigen::Vector3d(0.2 * double(i), 0.1 * double(i % 3), 1.0);
    path[i].yaw_rad = 0.05 * double(i);
    path[i].mode = static_cast<FlightModeId>(i % kFlightModeCount);
  }
  std::array<Waypoint, 2> bad_path{};
  bad_path[1].p_nav_m.x() = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix3d r_apply =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilted =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d p_ref(1.0, -2.0, 0.3);
  EstimateSample estimate;
  EstimateSample bad_estimate;
  bad_estimate.p_nav_m.y() = std::numeric_limits<double>::infinity();
  PositionControllerGains other_gains;
  other_gains.kp_per_s2 = 5.0;
  double sink = 0.0;
  int ok = 0;

  std::size_t allocations = 1;
  int eigen_failures = 1;
  {
    NoAllocScope scope;
    ok += generator.reset_to(Eigen::Vector3d::Zero(), 0.0);
    ok += generator.hold(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0);
    ok += generator.set_path(path) == PathRefusal::kNone;
    ok += generator.set_path(bad_path) == PathRefusal::kNotFinite;
    for (int k = 0; k < 3000; ++k) {
      const ReferenceSample r = generator.update(estimate, 0.01);
      const AttitudeThrustCommand u = controller.update(estimate, r, 0.01, true);
      // A crude vehicle: the estimate moves toward the reference.
      estimate.p_nav_m += 0.05 * (r.p_nav_m - estimate.p_nav_m);
      estimate.v_nav_mps = r.v_nav_mps;
      estimate.a_nav_mps2 = r.a_nav_mps2;
      sink += u.roll_rad + u.pitch_rad + u.thrust_fraction + u.yaw_rate_radps;
      if (k == 1000) {
        ok += generator.change_frame(r_apply, p_ref);
        ok += controller.change_frame(r_apply);
        estimate.p_nav_m = r_apply.transpose() * (estimate.p_nav_m - p_ref);
      }
    }
    ok += !generator.change_frame(tilted, p_ref);
    ok += !controller.change_frame(tilted);
    ok += generator.land_at(Eigen::Vector3d::Zero(), 0.3);
    generator.update(bad_estimate, 0.01);
    const AttitudeThrustCommand held =
        controller.update(bad_estimate, generator.last_output(), 0.01, true);
    sink += held.thrust_fraction;
    ok += controller.set_gains(other_gains);
    controller.update(estimate, generator.update(estimate, 0.01), 0.01, false);
    controller.reset();
    sink += controller.disturbance_estimate_n().norm() + controller.diagnostics().force_nav_n.z();
    allocations = scope.allocations();
    eigen_failures = scope.eigen_failures();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(eigen_failures, 0);
  EXPECT_EQ(ok, 10);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GT(generator.counters().waypoints_reached, 0u);  // the path really ran
}

}  // namespace
}  // namespace navbox::control
