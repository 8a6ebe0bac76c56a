#include "companion/vo/sim_vo_daemon.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

#include "hal/linux/monotonic_deadline.hpp"
#include "messages/loopback_config.hpp"
#include "messages/topics.hpp"

namespace navbox::vo {

SimVoDaemon::SimVoDaemon(const VoOptions& options)
    : options_(options), source_(options.sensor, options.seed, options.line) {
  for (std::size_t i = 0; i < kTakeBatch; ++i) {
    trigger_ptrs_[i] = &trigger_buf_[i];
    pose_ptrs_[i] = &pose_buf_[i];
  }
}

hal::Status SimVoDaemon::open() {
  link::DdsParticipant& p = participant_;
  const std::string config = options_.loopback ? link::loopback_config_xml() : std::string();
  if (auto s = p.open(options_.domain_id, config); !s) return s;
  const link::LinkQosOptions qos{};
  dds_entity_t t_trigger = 0, t_pose = 0, t_delta = 0;
  hal::Status s =
      p.create_topic(&navbox_msg_dds__TriggerEvent__desc, link::topic::kTrigger, t_trigger);
  if (s)
    s = p.create_topic(&navbox_msg_dds__SimCameraPose__desc, link::topic::kSimCameraPose, t_pose);
  if (s) s = p.create_topic(&navbox_msg_dds__DeltaPose__desc, link::topic::kDeltaPose, t_delta);
  if (s) s = p.create_reader(t_trigger, link::LinkTopic::kTrigger, qos, trigger_reader_);
  if (s) s = p.create_reader(t_pose, link::LinkTopic::kSimCameraPose, qos, pose_reader_);
  if (s) s = p.create_writer(t_delta, link::LinkTopic::kDeltaPose, qos, delta_writer_);
  if (!s) return s;
  const dds_entity_t ws = dds_create_waitset(p.get());
  if (ws < 0) return hal::Status::failure(hal::Errc::kIo, "dds_create_waitset", 0);
  waitset_.reset(ws);
  for (const link::DdsEntity* r : {&trigger_reader_, &pose_reader_}) {
    if (dds_set_status_mask(r->get(), DDS_DATA_AVAILABLE_STATUS) < 0 ||
        dds_waitset_attach(ws, r->get(), r->get()) < 0)
      return hal::Status::failure(hal::Errc::kIo, "dds_waitset_attach", 0);
  }
  return hal::Status::success();
}

void SimVoDaemon::take_triggers() {
  for (;;) {
    const dds_return_t n = dds_take(trigger_reader_.get(), trigger_ptrs_.data(), infos_.data(),
                                    kTakeBatch, kTakeBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto k = std::size_t(i);
      if (!infos_[k].valid_data) continue;
      ++triggers_;
      if (auto pair = pairing_.add_trigger(link::from_msg(trigger_buf_[k]))) source_.on_pair(*pair);
    }
    if (std::size_t(n) < kTakeBatch) return;
  }
}

void SimVoDaemon::take_poses() {
  for (;;) {
    const dds_return_t n =
        dds_take(pose_reader_.get(), pose_ptrs_.data(), infos_.data(), kTakeBatch, kTakeBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto k = std::size_t(i);
      if (!infos_[k].valid_data) continue;
      ++poses_;
      if (auto pair = pairing_.add_pose(link::from_msg(pose_buf_[k]))) source_.on_pair(*pair);
    }
    if (std::size_t(n) < kTakeBatch) return;
  }
}

void SimVoDaemon::publish_ready(std::int64_t now_ns) {
  while (auto d = source_.poll(now_ns)) {
    const link::DeltaPoseMsg m = link::to_msg(*d);
    if (dds_write(delta_writer_.get(), &m) < 0) {
      ++write_failures_;
    } else {
      ++published_;
    }
  }
}

void SimVoDaemon::print_stats(std::int64_t now_ns, bool final_line) {
  const double dt_s = double(now_ns - last_stats_ns_) * 1e-9;
  const double rate_hz = dt_s > 0.0 ? double(triggers_ - triggers_at_last_stats_) / dt_s : 0.0;
  dds_liveliness_changed_status_t live{};
  dds_get_liveliness_changed_status(trigger_reader_.get(), &live);
  const auto& c = pairing_.counters();
  std::fprintf(
      stderr,
      "navbox-vo%s: t=%.1fs triggers=%llu (%.1f Hz, expected %.1f) poses=%llu pairs=%llu "
      "delta_poses=%llu pending=%zu unpaired=%llu stale=%llu time_mismatch=%llu "
      "bad_pose=%llu write_failures=%llu rt=%s\n",
      final_line ? " (stopping)" : "", double(now_ns - start_ns_) * 1e-9,
      static_cast<unsigned long long>(triggers_), rate_hz, options_.expected_trigger_hz,
      static_cast<unsigned long long>(poses_), static_cast<unsigned long long>(c.paired),
      static_cast<unsigned long long>(published_), source_.sensor().pending(),
      static_cast<unsigned long long>(c.unpaired), static_cast<unsigned long long>(c.stale),
      static_cast<unsigned long long>(c.time_mismatch),
      static_cast<unsigned long long>(source_.rejected_poses() + source_.other_line()),
      static_cast<unsigned long long>(write_failures_), live.alive_count > 0 ? "alive" : "lost");
  if (triggers_ > 0 && rate_hz > 0.0 &&
      std::abs(rate_hz - options_.expected_trigger_hz) > 0.2 * options_.expected_trigger_hz &&
      !final_line) {
    std::fprintf(stderr, "navbox-vo: warning: trigger rate %.1f Hz differs from --f %.1f Hz\n",
                 rate_hz, options_.expected_trigger_hz);
  }
  last_stats_ns_ = now_ns;
  triggers_at_last_stats_ = triggers_;
}

int SimVoDaemon::run(const std::atomic<bool>& stop) {
  start_ns_ = last_stats_ns_ = hal::linux_port::monotonic_now_ns();
  const auto stats_period_ns = std::int64_t(options_.stats_period_s * 1e9);
  while (!stop.load(std::memory_order_relaxed)) {
    dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(2));
    take_triggers();
    take_poses();
    const std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
    publish_ready(now_ns);
    if (now_ns - last_stats_ns_ >= stats_period_ns) print_stats(now_ns, false);
  }
  print_stats(hal::linux_port::monotonic_now_ns(), true);
  return 0;
}

}  // namespace navbox::vo
