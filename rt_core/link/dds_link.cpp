#include "rt_core/link/dds_link.hpp"

#include "messages/topics.hpp"

namespace navbox::link {

DdsLink::DdsLink(const DdsLinkOptions& options, const LinkRings& rings)
    : options_(options), rings_(rings) {
  for (std::size_t i = 0; i < kTakeBatch; ++i) {
    delta_ptrs_[i] = &delta_buf_[i];
    prf_ptrs_[i] = &prf_buf_[i];
  }
}

hal::Status DdsLink::open() {
  close();
  const hal::Status s = open_entities();
  if (!s) close();
  return s;
}

void DdsLink::close() {
  waitset_.reset();
  for (DdsEntity* e : {&state_writer_, &trigger_writer_, &health_writer_, &sim_camera_pose_writer_,
                       &delta_pose_reader_, &prf_reader_})
    e->reset();
  participant_.close();
}

hal::Status DdsLink::open_entities() {
  DdsParticipant& p = participant_;
  if (auto s = p.open(options_.domain_id, options_.config_xml); !s) return s;
  const LinkQosOptions& q = options_.qos;

  dds_entity_t t_state = 0, t_trigger = 0, t_health = 0, t_cam = 0, t_delta = 0, t_prf = 0;
  hal::Status s = p.create_topic(&navbox_msg_dds__StateEstimate__desc, topic::kState, t_state);
  if (s) s = p.create_topic(&navbox_msg_dds__TriggerEvent__desc, topic::kTrigger, t_trigger);
  if (s) s = p.create_topic(&navbox_msg_dds__Health__desc, topic::kHealth, t_health);
  if (s) s = p.create_topic(&navbox_msg_dds__DeltaPose__desc, topic::kDeltaPose, t_delta);
  if (s) s = p.create_topic(&navbox_msg_dds__PrfObservation__desc, topic::kPrfObservation, t_prf);
  if (s && rings_.sim_camera_poses != nullptr)
    s = p.create_topic(&navbox_msg_dds__SimCameraPose__desc, topic::kSimCameraPose, t_cam);

  if (s) s = p.create_writer(t_state, LinkTopic::kState, q, state_writer_);
  if (s) s = p.create_writer(t_trigger, LinkTopic::kTrigger, q, trigger_writer_);
  if (s) s = p.create_writer(t_health, LinkTopic::kHealth, q, health_writer_);
  if (s && t_cam > 0)
    s = p.create_writer(t_cam, LinkTopic::kSimCameraPose, q, sim_camera_pose_writer_);
  if (s) s = p.create_reader(t_delta, LinkTopic::kDeltaPose, q, delta_pose_reader_);
  if (s) s = p.create_reader(t_prf, LinkTopic::kPrfObservation, q, prf_reader_);
  if (!s) return s;

  const uint32_t mask = DDS_DATA_AVAILABLE_STATUS | DDS_LIVELINESS_CHANGED_STATUS |
                        DDS_REQUESTED_DEADLINE_MISSED_STATUS;
  const dds_entity_t ws = dds_create_waitset(p.get());
  if (ws < 0) return hal::Status::failure(hal::Errc::kIo, "dds_create_waitset", 0);
  waitset_.reset(ws);
  for (const DdsEntity* r : {&delta_pose_reader_, &prf_reader_}) {
    if (dds_set_status_mask(r->get(), mask) < 0 || dds_waitset_attach(ws, r->get(), r->get()) < 0)
      return hal::Status::failure(hal::Errc::kIo, "dds_waitset_attach", 0);
  }
  return hal::Status::success();
}

bool DdsLink::wait_for_input(std::int64_t timeout_ns) {
  if (!waitset_.valid()) return false;
  return dds_waitset_wait(waitset_.get(), nullptr, 0, timeout_ns) > 0;
}

std::uint32_t DdsLink::matched_readers(LinkTopic t) const {
  const DdsEntity* w = nullptr;
  switch (t) {
    case LinkTopic::kState:
      w = &state_writer_;
      break;
    case LinkTopic::kTrigger:
      w = &trigger_writer_;
      break;
    case LinkTopic::kHealth:
      w = &health_writer_;
      break;
    case LinkTopic::kSimCameraPose:
      w = &sim_camera_pose_writer_;
      break;
    case LinkTopic::kDeltaPose:
    case LinkTopic::kPrfObservation:
      return 0;
  }
  if (w == nullptr || !w->valid()) return 0;
  dds_publication_matched_status_t m{};
  return dds_get_publication_matched_status(w->get(), &m) == DDS_RETCODE_OK ? m.current_count : 0;
}

void DdsLink::poll_once(std::int64_t now_ns) {
  if (!is_open()) return;
  publish_out_rings();
  take_delta_poses();
  take_prf_observations();
  update_status(now_ns);
}

void DdsLink::write(dds_entity_t writer, const void* sample, std::uint64_t& published) {
  if (dds_write(writer, sample) < 0) {
    ++counters_.write_failures;
  } else {
    ++published;
  }
}

void DdsLink::publish_out_rings() {
  const std::size_t n_max = options_.max_items_per_poll;
  // State: best effort keep-last 1; only the newest of a backlog matters, but
  // every item is drained so the ring never fills.
  StateEstimate state;
  bool have_state = false;
  for (std::size_t n = 0; n < n_max && rings_.state.try_pop(state); ++n) have_state = true;
  if (have_state) {
    const StateEstimateMsg m = to_msg(state);
    write(state_writer_.get(), &m, counters_.state_published);
  }

  estimation::TriggerEvent trigger;
  for (std::size_t n = 0; n < n_max && rings_.triggers.try_pop(trigger); ++n) {
    const TriggerEventMsg m = to_msg(trigger);
    write(trigger_writer_.get(), &m, counters_.triggers_published);
  }

  if (rings_.sim_camera_poses != nullptr) {
    SimCameraPose pose;
    for (std::size_t n = 0; n < n_max && rings_.sim_camera_poses->try_pop(pose); ++n) {
      const SimCameraPoseMsg m = to_msg(pose);
      write(sim_camera_pose_writer_.get(), &m, counters_.sim_camera_poses_published);
    }
  }

  Health health;
  for (std::size_t n = 0; n < n_max && rings_.health.try_pop(health); ++n) {
    const HealthMsg m = to_msg(health, counters_.rejections);
    write(health_writer_.get(), &m, counters_.health_published);
  }
}

void DdsLink::take_delta_poses() {
  std::size_t taken_total = 0;
  while (taken_total < options_.max_items_per_poll) {
    const dds_return_t n = dds_take(delta_pose_reader_.get(), delta_ptrs_.data(), infos_.data(),
                                    kTakeBatch, kTakeBatch);
    if (n < 0) {
      ++counters_.take_failures;
      return;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!infos_[k].valid_data) continue;  // dispose/unregister notifications
      ++counters_.delta_poses_received;
      if (const auto why = check(delta_buf_[k], options_.validation)) {
        counters_.rejections.add(*why);
        continue;
      }
      estimation::DeltaPose d = from_msg(delta_buf_[k]);
      d.q_c1_c2.normalize();
      if (rings_.delta_poses.try_push(d)) {
        ++counters_.delta_poses_accepted;
      } else {
        ++counters_.delta_pose_ring_drops;
      }
    }
    taken_total += static_cast<std::size_t>(n);
    if (static_cast<std::size_t>(n) < kTakeBatch) return;
  }
}

void DdsLink::take_prf_observations() {
  std::size_t taken_total = 0;
  while (taken_total < options_.max_items_per_poll) {
    const dds_return_t n =
        dds_take(prf_reader_.get(), prf_ptrs_.data(), infos_.data(), kTakeBatch, kTakeBatch);
    if (n < 0) {
      ++counters_.take_failures;
      return;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!infos_[k].valid_data) continue;
      ++counters_.prf_received;
      if (const auto why = check(prf_buf_[k], options_.validation)) {
        counters_.rejections.add(*why);
        continue;
      }
      estimation::PrfObservation o = from_msg(prf_buf_[k]);
      o.q_cam_prf.normalize();
      if (rings_.prf_observations.try_push(o)) {
        ++counters_.prf_accepted;
      } else {
        ++counters_.prf_ring_drops;
      }
    }
    taken_total += static_cast<std::size_t>(n);
    if (static_cast<std::size_t>(n) < kTakeBatch) return;
  }
}

void DdsLink::update_status(std::int64_t now_ns) {
  std::uint64_t deadline_total = 0, incompatible_total = 0, lost_total = 0;
  std::uint32_t alive = 0;
  for (const DdsEntity* r : {&delta_pose_reader_, &prf_reader_}) {
    dds_liveliness_changed_status_t live{};
    if (dds_get_liveliness_changed_status(r->get(), &live) == DDS_RETCODE_OK)
      alive += live.alive_count;
    dds_requested_incompatible_qos_status_t inc{};
    if (dds_get_requested_incompatible_qos_status(r->get(), &inc) == DDS_RETCODE_OK)
      incompatible_total += inc.total_count;
    dds_sample_lost_status_t lost{};
    if (dds_get_sample_lost_status(r->get(), &lost) == DDS_RETCODE_OK)
      lost_total += lost.total_count;
  }
  dds_requested_deadline_missed_status_t dl{};
  if (dds_get_requested_deadline_missed_status(delta_pose_reader_.get(), &dl) == DDS_RETCODE_OK)
    deadline_total = dl.total_count;
  counters_.delta_pose_deadline_misses = deadline_total;
  counters_.incompatible_qos = incompatible_total;
  counters_.samples_lost = lost_total;

  const bool was_alive = companion_.alive;
  companion_.alive_writers = alive;
  companion_.alive = alive > 0;
  if (was_alive && !companion_.alive) {
    ++companion_.losses;
    companion_.lost_at_ns = now_ns;
  } else if (!was_alive && companion_.alive) {
    companion_.alive_since_ns = now_ns;
  }
}

}  // namespace navbox::link
