// A DdsLink with its rings on a test domain (loopback config), plus a raw
// DDS participant in the same process for writing samples the way a hostile
// or buggy companion would.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "rt_core/link/dds_link.hpp"
#include "messages/loopback_config.hpp"
#include "messages/topics.hpp"
#include "tests/integration/link_test_samples.hpp"

namespace navbox::link::test {

struct LinkUnderTest {
  StateOutRing state;
  TriggerOutRing triggers;
  HealthOutRing health;
  SimCameraPoseOutRing sim_camera_poses;
  DeltaPoseInRing delta_poses;
  PrfInRing prf_observations;
  std::unique_ptr<DdsLink> link;

  hal::Status open(std::uint32_t domain_id, const LinkQosOptions& qos = {}) {
    DdsLinkOptions o;
    o.domain_id = domain_id;
    o.qos = qos;
    o.config_xml = test_config_xml();
    link = std::make_unique<DdsLink>(
        o, LinkRings{state, triggers, health, &sim_camera_poses, delta_poses, prf_observations});
    return link->open();
  }

  /// poll_once() every ms until pred() or timeout; returns pred().
  template <typename Pred>
  bool poll_until(Pred pred, double timeout_s) {
    const std::int64_t end_ns = monotonic_ns() + std::int64_t(timeout_s * 1e9);
    while (monotonic_ns() < end_ns) {
      link->poll_once(monotonic_ns());
      if (pred()) return true;
      link->wait_for_input(1'000'000);
    }
    link->poll_once(monotonic_ns());
    return pred();
  }
};

/// A writer of delta poses or PRFs on its own participant in this process.
struct RawCompanionWriter {
  DdsParticipant participant;
  DdsEntity delta_writer, prf_writer;

  hal::Status open(std::uint32_t domain_id, const LinkQosOptions& qos = {}) {
    if (auto s = participant.open(domain_id, test_config_xml()); !s) return s;
    dds_entity_t t_delta = 0, t_prf = 0;
    hal::Status s =
        participant.create_topic(&navbox_msg_dds__DeltaPose__desc, topic::kDeltaPose, t_delta);
    if (s)
      s = participant.create_topic(&navbox_msg_dds__PrfObservation__desc, topic::kPrfObservation,
                                   t_prf);
    if (s) s = participant.create_writer(t_delta, LinkTopic::kDeltaPose, qos, delta_writer);
    if (s) s = participant.create_writer(t_prf, LinkTopic::kPrfObservation, qos, prf_writer);
    return s;
  }

  static std::uint32_t matched(const DdsEntity& w) {
    dds_publication_matched_status_t m{};
    dds_get_publication_matched_status(w.get(), &m);
    return m.current_count;
  }
};

}  // namespace navbox::link::test
