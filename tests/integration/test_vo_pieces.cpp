// navbox-test-dds-link, part 4 (no DDS): the pieces of navbox-vo --source sim
// (trigger/pose pairing, the VO source on DDS-delivered truth, the command line).
#include <gtest/gtest.h>

#include "companion/vo/sim_vo_source.hpp"
#include "companion/vo/trigger_pose_pairing.hpp"
#include "companion/vo/vo_options.hpp"
#include "sim/world/camera_geometry.hpp"
#include "tests/integration/link_test_samples.hpp"

namespace navbox::vo {
namespace {

link::SimCameraPose pose_at(std::uint64_t seq) {
  return link::test::sample_camera_pose(0, seq, 0.1 * double(seq));
}
estimation::TriggerEvent trigger_at(std::uint64_t seq) {
  return {0, seq, std::int64_t(0.1 * double(seq) * 1e9)};
}

TEST(DdsLinkVoPairing, PairsWhicheverHalfComesFirstInSeqOrder) {
  TriggerPosePairing p;
  EXPECT_FALSE(p.add_trigger(trigger_at(1)));
  auto a = p.add_pose(pose_at(1));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->trigger.seq, 1u);
  EXPECT_EQ(a->pose.seq, 1u);
  EXPECT_FALSE(p.add_pose(pose_at(2)));
  auto b = p.add_trigger(trigger_at(2));
  ASSERT_TRUE(b);
  EXPECT_EQ(b->pose.p_nav_cam_m, pose_at(2).p_nav_cam_m);
  EXPECT_EQ(p.counters().paired, 2u);
}

TEST(DdsLinkVoPairing, StaleMismatchedDuplicateAndUnpairedAreCounted) {
  TriggerPosePairing p;
  EXPECT_FALSE(p.add_trigger(trigger_at(3)));  // 3 waits for its pose
  EXPECT_FALSE(p.add_trigger(trigger_at(5)));
  ASSERT_TRUE(p.add_pose(pose_at(5)));
  EXPECT_FALSE(p.add_pose(pose_at(3)));  // completes after 5 was released
  EXPECT_EQ(p.counters().stale, 1u);

  EXPECT_FALSE(p.add_trigger(trigger_at(6)));
  EXPECT_FALSE(p.add_trigger(trigger_at(6)));
  EXPECT_EQ(p.counters().duplicate, 1u);

  link::SimCameraPose late = pose_at(7);
  late.t_ns += 1;
  EXPECT_FALSE(p.add_trigger(trigger_at(7)));
  EXPECT_FALSE(p.add_pose(late));
  EXPECT_EQ(p.counters().time_mismatch, 1u);

  EXPECT_FALSE(p.add_trigger(trigger_at(8)));
  EXPECT_FALSE(p.add_trigger(trigger_at(8 + TriggerPosePairing::kSlots)));  // evicts 8
  EXPECT_EQ(p.counters().unpaired, 1u);
  EXPECT_EQ(p.counters().paired, 1u);
  EXPECT_EQ(p.last_released_seq(), 5u);
}

TEST(DdsLinkVoSource, DeltaPoseIsTheRelativeCameraPoseAfterTheDelay) {
  sim::KeyframeVoOptions o;
  o.add_noise = false;
  o.noise_factor_enabled = false;
  o.delay_ns = 50'000'000;
  SimVoSource source(o, 1, 0);
  const link::SimCameraPose c1 = pose_at(1), c2 = pose_at(2);
  ASSERT_TRUE(source.on_pair({trigger_at(1), c1}));
  ASSERT_TRUE(source.on_pair({trigger_at(2), c2}));
  EXPECT_FALSE(source.poll(c2.t_ns + o.delay_ns - 1));  // not before the delay
  const auto d = source.poll(c2.t_ns + o.delay_ns);
  ASSERT_TRUE(d);
  const sim::CameraPose rel =
      sim::relative_pose({c1.p_nav_cam_m, c1.q_nav_cam}, {c2.p_nav_cam_m, c2.q_nav_cam});
  EXPECT_LT((d->p_c1_c2 - rel.p_nav_cam_m).norm(), 1e-12);
  EXPECT_LT(d->q_c1_c2.angularDistance(rel.q_nav_cam), 1e-9);
  EXPECT_EQ(d->seq_start, 1u);
  EXPECT_EQ(d->seq_end, 2u);

  link::SimCameraPose bad = pose_at(3);
  bad.q_nav_cam.coeffs() *= 2.0;
  EXPECT_FALSE(source.on_pair({trigger_at(3), bad}));
  EXPECT_EQ(source.rejected_poses(), 1u);
  estimation::TriggerEvent other = trigger_at(4);
  other.line = 1;
  EXPECT_FALSE(source.on_pair({other, pose_at(4)}));
  EXPECT_EQ(source.other_line(), 1u);
}

TEST(DdsLinkVoOptions, ParsesAndRejectsWithClearErrors) {
  VoOptions o;
  std::string error;
  const char* ok[] = {"navbox-vo", "--source", "sim", "--domain", "12",
                      "--delay",   "0.2",      "--f", "15"};
  ASSERT_TRUE(parse_vo_options(9, ok, o, error)) << error;
  EXPECT_EQ(o.domain_id, 12u);
  EXPECT_EQ(o.sensor.delay_ns, 200'000'000);
  EXPECT_EQ(o.expected_trigger_hz, 15.0);
  EXPECT_FALSE(o.sensor.noise_factor_enabled);

  const char* no_source[] = {"navbox-vo"};
  EXPECT_FALSE(parse_vo_options(1, no_source, o, error));
  EXPECT_NE(error.find("--source is required"), std::string::npos);
  const char* bad_delay[] = {"navbox-vo", "--source", "sim", "--delay", "x"};
  EXPECT_FALSE(parse_vo_options(5, bad_delay, o, error));
  EXPECT_NE(error.find("--delay"), std::string::npos);
  const char* bad_domain[] = {"navbox-vo", "--source", "sim", "--domain", "999"};
  EXPECT_FALSE(parse_vo_options(5, bad_domain, o, error));
  const char* unknown[] = {"navbox-vo", "--source", "sim", "--frobnicate"};
  EXPECT_FALSE(parse_vo_options(4, unknown, o, error));
  EXPECT_NE(error.find("--help"), std::string::npos);
  const char* help[] = {"navbox-vo", "--help"};
  ASSERT_TRUE(parse_vo_options(2, help, o, error));
  EXPECT_TRUE(o.help);
}

}  // namespace
}  // namespace navbox::vo
