// navbox-test-dds-link, part 2 (one process, real DDS over loopback): hostile
// samples from a raw writer are rejected and counted and never reach the
// in-ring; a flood beyond the in-ring's capacity is counted as drops; RT-side
// items in the out-rings are published.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/common/dds_domain_lease.hpp"
#include "tests/integration/link_test_fixture.hpp"

namespace navbox::link {
namespace {

using test::LinkUnderTest;
using test::RawCompanionWriter;

TEST(DdsLinkInProcess, HostileSamplesAreRejectedAndCountedNothingReachesTheRing) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain).ok()) << rt.link->error_detail();
  RawCompanionWriter companion;
  ASSERT_TRUE(companion.open(domain).ok()) << companion.participant.error_detail();
  ASSERT_TRUE(rt.poll_until(
      [&] {
        return RawCompanionWriter::matched(companion.delta_writer) > 0 &&
               RawCompanionWriter::matched(companion.prf_writer) > 0;
      },
      5.0))
      << "raw writer never matched the link's readers on domain " << domain;

  const DeltaPoseMsg good = to_msg(test::sample_delta_pose(0, 10));
  std::vector<DeltaPoseMsg> hostile(6, good);
  hostile[0].p_c1_c2_m[2] = std::numeric_limits<double>::quiet_NaN();
  hostile[1].keyframe_count = 99;
  hostile[2].seq_end = hostile[2].seq_start - 2;
  hostile[3].covariance[5 * 6 + 5] = -1e-4;      // non-PD
  for (double& q : hostile[4].q_c1_c2) q = 0.0;  // norm 0
  hostile[5].line = 42;
  for (const auto& m : hostile)
    ASSERT_EQ(dds_write(companion.delta_writer.get(), &m), DDS_RETCODE_OK);
  PrfObservationMsg prf = to_msg(estimation::PrfObservation{});
  prf.seq = 3;
  prf.q_cam_prf[0] = std::numeric_limits<double>::infinity();
  ASSERT_EQ(dds_write(companion.prf_writer.get(), &prf), DDS_RETCODE_OK);

  const DdsLinkCounters& c = rt.link->counters();
  ASSERT_TRUE(
      rt.poll_until([&] { return c.delta_poses_received == 6 && c.prf_received == 1; }, 3.0))
      << "received " << c.delta_poses_received << " delta poses, " << c.prf_received << " PRFs";
  EXPECT_EQ(c.rejections[LinkRejection::kNonFinite], 2u);  // NaN delta pose + Inf PRF
  EXPECT_EQ(c.rejections[LinkRejection::kKeyframeCount], 1u);
  EXPECT_EQ(c.rejections[LinkRejection::kSeqOrder], 1u);
  EXPECT_EQ(c.rejections[LinkRejection::kCovarianceNotPd], 1u);
  EXPECT_EQ(c.rejections[LinkRejection::kQuaternionNorm], 1u);
  EXPECT_EQ(c.rejections[LinkRejection::kUnknownLine], 1u);
  EXPECT_EQ(c.rejections.total(), 7u);
  EXPECT_EQ(c.delta_poses_accepted, 0u);
  EXPECT_EQ(c.prf_accepted, 0u);
  EXPECT_EQ(rt.delta_poses.size_approx(), 0u);
  EXPECT_EQ(rt.prf_observations.size_approx(), 0u);

  // The good sample after the hostile ones does get through, unchanged.
  ASSERT_EQ(dds_write(companion.delta_writer.get(), &good), DDS_RETCODE_OK);
  ASSERT_TRUE(rt.poll_until([&] { return c.delta_poses_accepted == 1; }, 3.0));
  estimation::DeltaPose d;
  ASSERT_TRUE(rt.delta_poses.try_pop(d));
  EXPECT_EQ(d.seq_start, good.seq_start);
  EXPECT_EQ(d.covariance, from_msg(good).covariance);
  EXPECT_EQ(c.rejections.total(), 7u);
}

TEST(DdsLinkInProcess, FloodBeyondTheInRingIsCountedAsDrops) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain).ok()) << rt.link->error_detail();
  RawCompanionWriter companion;
  ASSERT_TRUE(companion.open(domain).ok());
  ASSERT_TRUE(
      rt.poll_until([&] { return RawCompanionWriter::matched(companion.delta_writer) > 0; }, 5.0));

  // Nobody pops the in-ring (a stalled filter thread). Batches smaller than
  // the reader history, so DDS itself does not overwrite anything.
  const DdsLinkCounters& c = rt.link->counters();
  constexpr std::uint64_t kBatches = 5, kBatch = 16;
  for (std::uint64_t b = 0; b < kBatches; ++b) {
    for (std::uint64_t i = 0; i < kBatch; ++i) {
      const DeltaPoseMsg m = to_msg(test::sample_delta_pose(0, 1 + b * kBatch + i));
      ASSERT_EQ(dds_write(companion.delta_writer.get(), &m), DDS_RETCODE_OK);
    }
    const std::uint64_t expected = (b + 1) * kBatch;
    ASSERT_TRUE(rt.poll_until([&] { return c.delta_poses_received >= expected; }, 3.0))
        << "batch " << b << ": received " << c.delta_poses_received;
  }
  EXPECT_EQ(c.delta_poses_received, kBatches * kBatch);
  EXPECT_EQ(c.delta_poses_accepted, DeltaPoseInRing::capacity());
  EXPECT_EQ(c.delta_pose_ring_drops, kBatches * kBatch - DeltaPoseInRing::capacity());
  EXPECT_EQ(rt.delta_poses.size_approx(), DeltaPoseInRing::capacity());
  EXPECT_EQ(c.rejections.total(), 0u);
  // The ring holds the oldest samples in order: drops happen at the newest end.
  estimation::DeltaPose d;
  ASSERT_TRUE(rt.delta_poses.try_pop(d));
  EXPECT_EQ(d.seq_start, 1u);
}

TEST(DdsLinkInProcess, OutRingsArePublishedAndStateIsLatestOnly) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain).ok()) << rt.link->error_detail();
  DdsParticipant sub;
  ASSERT_TRUE(sub.open(domain, test::test_config_xml()).ok());
  dds_entity_t t_trigger = 0, t_state = 0;
  ASSERT_TRUE(
      sub.create_topic(&navbox_msg_dds__TriggerEvent__desc, topic::kTrigger, t_trigger).ok());
  ASSERT_TRUE(sub.create_topic(&navbox_msg_dds__StateEstimate__desc, topic::kState, t_state).ok());
  DdsEntity trigger_reader, state_reader;
  ASSERT_TRUE(
      sub.create_reader(t_trigger, LinkTopic::kTrigger, LinkQosOptions{}, trigger_reader).ok());
  ASSERT_TRUE(sub.create_reader(t_state, LinkTopic::kState, LinkQosOptions{}, state_reader).ok());
  ASSERT_TRUE(rt.poll_until(
      [&] {
        return rt.link->matched_readers(LinkTopic::kTrigger) > 0 &&
               rt.link->matched_readers(LinkTopic::kState) > 0;
      },
      5.0));

  for (std::uint64_t k = 1; k <= 5; ++k)
    ASSERT_TRUE(rt.triggers.try_push({0, k, std::int64_t(k) * 100}));
  for (int k = 1; k <= 3; ++k) {
    StateEstimate s;
    s.t_ns = k;
    ASSERT_TRUE(rt.state.try_push(s));
  }
  rt.link->poll_once(test::monotonic_ns());
  EXPECT_EQ(rt.link->counters().triggers_published, 5u);
  EXPECT_EQ(rt.link->counters().state_published, 1u);  // the newest of the backlog
  EXPECT_EQ(rt.state.size_approx(), 0u);

  std::array<TriggerEventMsg, 8> buf{};
  std::array<void*, 8> ptrs{};
  std::array<dds_sample_info_t, 8> infos{};
  for (std::size_t i = 0; i < buf.size(); ++i) ptrs[i] = &buf[i];
  std::size_t got = 0;
  const std::int64_t end_ns = test::monotonic_ns() + 3'000'000'000;
  while (got < 5 && test::monotonic_ns() < end_ns) {
    const dds_return_t n = dds_take(trigger_reader.get(), ptrs.data(), infos.data(), 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      EXPECT_EQ(buf[std::size_t(i)].seq, got + 1);
      EXPECT_EQ(buf[std::size_t(i)].t_ns, std::int64_t(got + 1) * 100);
      ++got;
    }
    if (got < 5) dds_sleepfor(DDS_MSECS(1));
  }
  EXPECT_EQ(got, 5u);
  StateEstimateMsg state{};
  void* sp = &state;
  dds_sample_info_t si{};
  dds_return_t n = 0;
  for (int i = 0; i < 3000 && n <= 0; ++i) {
    n = dds_take(state_reader.get(), &sp, &si, 1, 1);
    if (n <= 0) dds_sleepfor(DDS_MSECS(1));
  }
  ASSERT_EQ(n, 1);
  EXPECT_EQ(state.t_ns, 3);
}

TEST(DdsLinkInProcess, DeadlineMissesAndIncompatibleWritersAreCounted) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  LinkQosOptions qos;
  qos.delta_pose_deadline_ns = 30'000'000;  // short, to keep the test fast
  LinkUnderTest rt;
  ASSERT_TRUE(rt.open(domain, qos).ok()) << rt.link->error_detail();
  RawCompanionWriter companion;
  ASSERT_TRUE(companion.open(domain, qos).ok());
  ASSERT_TRUE(
      rt.poll_until([&] { return RawCompanionWriter::matched(companion.delta_writer) > 0; }, 5.0));
  const DdsLinkCounters& c = rt.link->counters();
  EXPECT_EQ(c.delta_pose_deadline_misses, 0u);
  const DeltaPoseMsg m = to_msg(test::sample_delta_pose(0, 1));
  ASSERT_EQ(dds_write(companion.delta_writer.get(), &m), DDS_RETCODE_OK);
  // Then silence: more than two deadlines.
  EXPECT_TRUE(rt.poll_until([&] { return c.delta_pose_deadline_misses >= 2; }, 1.0))
      << "deadline misses: " << c.delta_pose_deadline_misses;
  EXPECT_EQ(c.delta_poses_accepted, 1u);

  // A companion writer that offers a longer liveliness lease than the link
  // requests (e.g. built with other settings) never matches: reported.
  LinkQosOptions lax = qos;
  lax.liveliness_lease_ns = 10 * qos.liveliness_lease_ns;
  RawCompanionWriter lax_companion;
  ASSERT_TRUE(lax_companion.open(domain, lax).ok());
  EXPECT_TRUE(rt.poll_until([&] { return c.incompatible_qos > 0; }, 3.0));
  EXPECT_EQ(RawCompanionWriter::matched(lax_companion.delta_writer), 0u);
}

TEST(DdsLinkConfig, LoopbackFileMatchesTheBuiltInConfig) {
  std::ifstream in(NAVBOX_LINK_LOOPBACK_XML);
  ASSERT_TRUE(in.good()) << "cannot read " << NAVBOX_LINK_LOOPBACK_XML;
  std::stringstream text;
  text << in.rdbuf();
  // Drop comments and the whitespace between tags.
  const std::string raw = text.str();
  std::string xml;
  for (std::size_t i = 0; i < raw.size();) {
    if (raw.compare(i, 4, "<!--") == 0) {
      const std::size_t e = raw.find("-->", i);
      i = e == std::string::npos ? raw.size() : e + 3;
    } else if (std::isspace(static_cast<unsigned char>(raw[i])) &&
               (xml.empty() || xml.back() == '>')) {
      ++i;  // whitespace after a tag (or at the start)
    } else {
      xml += raw[i++];
    }
  }
  EXPECT_EQ(xml, loopback_config_xml());
}

TEST(DdsLinkInProcess, OpenFailsClearlyOnABadDomain) {
  LinkUnderTest rt;
  const hal::Status s = rt.open(4000);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code, hal::Errc::kInvalidArgument);
  EXPECT_STRNE(rt.link->error_detail(), "");
  EXPECT_FALSE(rt.link->is_open());
  rt.link->poll_once(0);  // harmless on a link that did not open
  EXPECT_EQ(rt.link->counters().state_published, 0u);
}

}  // namespace
}  // namespace navbox::link
