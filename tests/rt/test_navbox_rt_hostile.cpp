// navbox-rt-sim on pc-sim while a hostile companion writes malformed delta poses
// on its DDS topic next to the real navbox-vo: NaN, keyframe_count 99,
// seq_end < seq_start, a covariance that is not positive definite, a zero
// quaternion, an unknown trigger line, and well-formed ones naming trigger
// ids that never happened. The link rejects and counts the malformed ones,
// the filter rejects and counts the unknown trigger ids, and the RT threads
// go on undisturbed: zero allocations, the real delta poses still used, the
// estimate still with the truth.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <limits>
#include <thread>
#include <vector>

#include "messages/dds_participant.hpp"
#include "messages/loopback_config.hpp"
#include "messages/msg_conversions.hpp"
#include "messages/topics.hpp"
#include "tests/integration/link_test_samples.hpp"
#include "tests/common/dds_domain_lease.hpp"
#include "tests/rt/process_helpers.hpp"

namespace {

using namespace navbox::link;
using namespace navbox::rt_test;

std::vector<DeltaPoseMsg> hostile_samples(std::uint64_t k) {
  const DeltaPoseMsg good = to_msg(test::sample_delta_pose(0, 900'000 + 10 * k));
  std::vector<DeltaPoseMsg> h(7, good);
  h[0].p_c1_c2_m[2] = std::numeric_limits<double>::quiet_NaN();
  h[1].keyframe_count = 99;
  h[2].seq_end = h[2].seq_start - 2;
  h[3].covariance[5 * 6 + 5] = -1e-4;
  for (double& q : h[4].q_c1_c2) q = 0.0;
  h[5].line = 42;
  // h[6] is well formed: its trigger ids never happened (the filter's to refuse).
  return h;
}

TEST(NavboxRtHostile, MalformedAndUnknownDeltaPosesAreCountedAndTheRtThreadsGoOn) {
  const navbox::test::DdsDomainLease lease;
  const std::uint32_t domain = lease.id();
  const std::string d = std::to_string(domain);
  const std::string json = ::testing::TempDir() + "/navbox_rt_hostile_" + d + ".json";
  const pid_t vo = spawn({NAVBOX_VO, "--source", "sim", "--domain", d, "--loopback", "--f", "14.6"});
  const pid_t rt = spawn({NAVBOX_RT_SIM, "--board", NAVBOX_BOARDS "/pc-sim", "--duration", "10", "--domain", d,
                          "--loopback", "--quiet", "--best-effort", "--json", json});
  ASSERT_GT(vo, 0);
  ASSERT_GT(rt, 0);

  DdsParticipant participant;
  ASSERT_TRUE(participant.open(domain, loopback_config_xml()).ok()) << participant.error_detail();
  dds_entity_t topic_entity = 0;
  ASSERT_TRUE(participant.create_topic(&navbox_msg_dds__DeltaPose__desc, topic::kDeltaPose, topic_entity).ok());
  DdsEntity writer;
  ASSERT_TRUE(participant.create_writer(topic_entity, LinkTopic::kDeltaPose, LinkQosOptions{}, writer).ok());
  // Wait for navbox-rt's reader, then write 7 bad samples every 50 ms for 4 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(6);
  dds_publication_matched_status_t matched{};
  while (std::chrono::steady_clock::now() < deadline) {
    dds_get_publication_matched_status(writer.get(), &matched);
    if (matched.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(matched.current_count, 0u) << "navbox-rt's delta-pose reader never matched";
  std::uint64_t written = 0;
  for (std::uint64_t k = 0; k < 80; ++k) {
    for (const auto& m : hostile_samples(k)) written += dds_write(writer.get(), &m) == DDS_RETCODE_OK ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(written, 80u * 7u);

  ASSERT_EQ(wait_exit(rt), 0);
  kill(vo, SIGTERM);
  wait_exit(vo);
  const nlohmann::json report = read_report(json);
  ASSERT_TRUE(report.is_object());
  // Malformed samples: the link's counted rejections (6 per batch).
  EXPECT_GE(report.at("link").at("rejected").get<double>(), 6.0 * 70);
  // Well-formed samples with unknown trigger ids: refused by the filter, counted.
  bool trigger_refusal = false;
  for (const auto& [reason, count] : report.at("filter_rejections").items()) {
    if (reason.find("trigger") != std::string::npos && count.get<double>() > 0) trigger_refusal = true;
  }
  EXPECT_TRUE(trigger_refusal) << report.at("filter_rejections");
  // The RT threads went on: no allocation, the real VO still used, the estimate still right.
  for (const char* name : {"imu", "trigger", "filter", "control", "world"}) {
    EXPECT_EQ(report.at("threads").at(name).at("allocations_after_start").get<std::uint64_t>(), 0u) << name;
  }
  EXPECT_GT(report.at("filter").at("delta_pose_updates").get<double>(), 50.0);
  EXPECT_LT(report.at("estimate_error").at("max_position_m").get<double>(), 0.3);
}

}  // namespace
