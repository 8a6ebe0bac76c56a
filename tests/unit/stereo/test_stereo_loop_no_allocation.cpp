// The stereo loop allocates nothing per frame after start-up: capture from a
// source with fixed buffers, rectification, submit and collect on the
// in-process SGM backend (two threads), the DDS samples filled and written
// (left_rect, disparity and depth every frame) — counted with the
// project's counting allocator on the loop's thread. Cyclone's own buffers
// come from malloc inside libddsc (4 calls per dds_write of these samples)
// and are not seen by the counter.
#include <gtest/gtest.h>
#include <unistd.h>

#include "companion/stereo/daemon/dds_stereo_publisher.hpp"
#include "companion/stereo/daemon/stereo_loop.hpp"
#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "messages/loopback_config.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/common/dds_domain_lease.hpp"
#include "tests/unit/stereo/scripted_frame_source.hpp"
#include "tests/unit/stereo/stereo_loop_fixture.hpp"

namespace navbox::stereo::test {
namespace {

TEST(StereoLoopNoAllocation, CaptureRectifyMatchAndDdsPublishAllocateNothingPerFrame) {
  const navbox::test::DdsDomainLease lease;
  LoopViews views;
  ScriptedFrameSource source(views.left, views.right);
  source.endless(0);
  const StereoRectifier rectifier(ideal_pair_calibration());
  CpuSgmBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, {.threads = 2});
  StereoPublisherOptions p;
  p.domain_id = lease.id();
  p.config_xml = link::loopback_config_xml(20, "navbox-test-" + std::to_string(getpid()));
  p.width_px = kLoopWidthPx;
  p.height_px = kLoopHeightPx;
  p.fx_px = rectifier.fx_px();
  p.baseline_m = rectifier.baseline_m();
  p.disparities = kLoopDisparities;
  p.depth_every = 1;
  DdsStereoPublisher publisher(p);
  ASSERT_TRUE(publisher.open().ok()) << publisher.error_detail();
  StereoOutput* outputs[1] = {&publisher};
  StereoLoopOptions o;
  o.progress_period_s = 0.0;
  o.series_capacity = 64;  // the rings wrap during the counted frames
  StereoLoop loop(source, rectifier, backend, outputs, o);
  for (int i = 0; i < 8; ++i)
    ASSERT_TRUE(loop.step());  // start-up: first frames through every stage

  const std::uint64_t out_before = loop.counters().pairs_out;
  executive::AllocationScope scope;
  for (int i = 0; i < 200; ++i) loop.step();
  const std::size_t allocations = scope.allocations();
  const std::size_t deallocations = scope.deallocations();
  const std::uint64_t frames = loop.counters().pairs_out - out_before;

  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(deallocations, 0u);
  EXPECT_GE(frames, 90u);
  EXPECT_EQ(loop.counters().lost_total(), 0u);
  EXPECT_EQ(publisher.counters().write_failures, 0u);
  EXPECT_EQ(publisher.counters().depth, publisher.counters().disparity);
}

}  // namespace
}  // namespace navbox::stereo::test
