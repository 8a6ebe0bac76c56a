#include "rt_core/app/health_report.hpp"

#include <algorithm>
#include <cmath>

#include "rt_core/math/rotation.hpp"

namespace navbox::app {

namespace {

double us(std::int64_t ns) { return double(ns) * 1e-3; }

struct TaskFigures {
  executive::ExecutionProbeSnapshot exec{};
  executive::DeadlineStats deadline{};
  bool have_exec = false, have_deadline = false;
};

TaskFigures figures_of(const TaskStats& t) {
  TaskFigures f;
  f.have_exec = t.probe.snapshot(f.exec);
  f.have_deadline = t.deadline.snapshot(f.deadline);
  return f;
}

}  // namespace

EstimateError estimate_error(const RtChannels& channels) {
  EstimateError e;
  FastState fast;
  TruthSample truth;
  if (!channels.fast_state.try_read(fast) || !channels.truth.try_read(truth) || truth.t_ns == 0 || fast.t_ns == 0) {
    return e;
  }
  // Both are the newest samples; they differ by at most one IMU period, so
  // the position is compared after moving the truth to the estimate's time.
  const double dt_s = double(fast.t_ns - truth.t_ns) * 1e-9;
  if (std::abs(dt_s) > 0.005) return e;
  const Eigen::Vector3d p_true = truth.p_nav_body_m + truth.v_nav_body_mps * dt_s;
  e.valid = true;
  e.position_m = (fast.x.p_nav_body_m - p_true).norm();
  e.velocity_mps = (fast.x.v_nav_body_mps - truth.v_nav_body_mps).norm();
  const Eigen::Matrix3d c = (fast.x.q_nav_body * truth.q_nav_body.conjugate()).toRotationMatrix();
  e.yaw_rad = std::atan2(c(1, 0), c(0, 0));
  return e;
}

HealthReporter::HealthReporter(std::vector<TaskStats*> tasks, RtChannels& channels, const LinkTask& link,
                               std::int64_t t0_ns)
    : tasks_(std::move(tasks)), channels_(channels), link_(link), t0_ns_(t0_ns), last_ns_(t0_ns),
      last_steps_(tasks_.size(), 0), rates_hz_(tasks_.size(), 0.0) {}

void HealthReporter::sample_error() {
  const EstimateError e = estimate_error(channels_);
  if (!e.valid) return;
  sum_p2_ += e.position_m * e.position_m;
  sum_v2_ += e.velocity_mps * e.velocity_mps;
  sum_yaw2_ += e.yaw_rad * e.yaw_rad;
  max_p_ = std::max(max_p_, e.position_m);
  ++error_samples_;
}

void HealthReporter::print_line(std::FILE* out, std::int64_t now_ns) {
  const double dt_s = std::max(1e-3, double(now_ns - last_ns_) * 1e-9);
  last_ns_ = now_ns;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const std::uint64_t steps = tasks_[i]->steps.load(std::memory_order_relaxed);
    rates_hz_[i] = double(steps - last_steps_[i]) / dt_s;
    last_steps_[i] = steps;
  }
  if (out == nullptr) return;
  std::fprintf(out, "t=%6.1f s", double(now_ns - t0_ns_) * 1e-9);
  TruthSample truth;
  if (channels_.truth.try_read(truth) && truth.phase && truth.phase[0]) std::fprintf(out, " [%s]", truth.phase);
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const TaskFigures f = figures_of(*tasks_[i]);
    std::fprintf(out, " | %s %.0f Hz miss %llu", tasks_[i]->name, rates_hz_[i],
                 static_cast<unsigned long long>(f.deadline.overruns));
  }
  FilterStatus fs;
  if (channels_.filter_status.try_read(fs)) {
    const std::uint64_t dp = fs.counters.delta_pose_updates;
    std::fprintf(out, " | slots %d dp %.1f/s rej %llu", fs.slot_count, double(dp - last_delta_poses_) / dt_s,
                 static_cast<unsigned long long>(fs.rejections_total));
    last_delta_poses_ = dp;
  }
  std::fprintf(out, " | q imu %zu trig %zu dp %zu", channels_.imu_samples.size_approx(),
               channels_.triggers.size_approx(), channels_.delta_poses.size_approx());
  LinkStatus ls;
  if (link_.status().try_read(ls)) std::fprintf(out, " | vo %s", ls.companion.alive ? "alive" : "LOST");
  const EstimateError e = estimate_error(channels_);
  if (e.valid) {
    std::fprintf(out, " | err p %.3f m v %.3f m/s yaw %.2f deg", e.position_m, e.velocity_mps,
                 e.yaw_rad * 180.0 / 3.14159265358979);
  }
  std::fputc('\n', out);
  std::fflush(out);
}

void HealthReporter::fill(link::Health& out, std::int64_t now_ns) const {
  out = link::Health{};
  out.t_ns = now_ns;
  for (std::size_t i = 0; i < tasks_.size() && i < out.threads.size(); ++i) {
    const TaskFigures f = figures_of(*tasks_[i]);
    link::ThreadHealth& t = out.threads[i];
    link::set_health_name(t.name, tasks_[i]->name);
    t.rate_hz = rates_hz_[i];
    t.deadline_misses = f.deadline.overruns;
    t.exec_max_us = us(f.exec.execution.count ? f.exec.execution.max_ns : 0);
    t.exec_p99_us = us(f.exec.execution.p99_ns());
    out.thread_count = std::uint32_t(i + 1);
  }
  auto queue = [&](const char* name, std::size_t depth, std::size_t capacity, std::uint64_t drops) {
    if (out.queue_count >= out.queues.size()) return;
    link::QueueHealth& q = out.queues[out.queue_count++];
    link::set_health_name(q.name, name);
    q.depth = std::uint32_t(depth);
    q.capacity = std::uint32_t(capacity);
    q.drops = drops;
  };
  queue("imu", channels_.imu_samples.size_approx(), channels_.imu_samples.capacity(), channels_.imu_samples_drops.value());
  queue("snapshots", channels_.snapshots.size_approx(), channels_.snapshots.capacity(), channels_.snapshots_drops.value());
  queue("triggers", channels_.triggers.size_approx(), channels_.triggers.capacity(), channels_.triggers_drops.value());
  queue("triggers_out", channels_.triggers_out.size_approx(), channels_.triggers_out.capacity(), channels_.triggers_out_drops.value());
  queue("state_out", channels_.state_out.size_approx(), channels_.state_out.capacity(), channels_.state_out_drops.value());
  queue("sim_poses", channels_.sim_camera_poses.size_approx(), channels_.sim_camera_poses.capacity(), channels_.sim_camera_poses_drops.value());
  queue("delta_poses", channels_.delta_poses.size_approx(), channels_.delta_poses.capacity(), 0);
  queue("prf", channels_.prf_observations.size_approx(), channels_.prf_observations.capacity(), 0);
  FilterStatus fs;
  if (channels_.filter_status.try_read(fs)) out.filter_rejections = fs.rejections;
}

void HealthReporter::print_final(std::FILE* out) const {
  std::fprintf(out, "\nthread     steps      exec p50/p99/max [us]     wake-up p99/max [us]  overruns  skipped  allocs\n");
  for (const TaskStats* t : tasks_) {
    const TaskFigures f = figures_of(*t);
    const auto& x = f.exec.execution;
    const auto& w = f.deadline.wakeup_latency;
    std::fprintf(out, "%-8s %8llu   %8.1f %8.1f %9.1f   %9.1f %9.1f   %8llu %8llu  %6llu%s\n", t->name,
                 static_cast<unsigned long long>(t->steps.load()), us(x.p50_ns()), us(x.p99_ns()),
                 us(x.count ? x.max_ns : 0), us(w.p99_ns()), us(w.count ? w.max_ns : 0),
                 static_cast<unsigned long long>(f.deadline.overruns),
                 static_cast<unsigned long long>(f.deadline.skipped_periods),
                 static_cast<unsigned long long>(t->audit.allocations()), t->audit.counting() ? "" : " (not counted)");
  }
  const double rms_p = error_samples_ ? std::sqrt(sum_p2_ / double(error_samples_)) : 0.0;
  const double rms_v = error_samples_ ? std::sqrt(sum_v2_ / double(error_samples_)) : 0.0;
  const double rms_yaw = error_samples_ ? std::sqrt(sum_yaw2_ / double(error_samples_)) : 0.0;
  FilterStatus fs;
  const bool have_fs = channels_.filter_status.try_read(fs);
  LinkStatus ls;
  const bool have_ls = link_.status().try_read(ls);
  if (have_fs) {
    std::fprintf(out, "filter: %llu cycles, %llu clones, %llu delta poses, %llu baro, %llu gravity updates, %llu rejections\n",
                 static_cast<unsigned long long>(fs.cycles), static_cast<unsigned long long>(fs.counters.clones_taken),
                 static_cast<unsigned long long>(fs.counters.delta_pose_updates),
                 static_cast<unsigned long long>(fs.counters.baro_updates),
                 static_cast<unsigned long long>(fs.counters.gravity_updates),
                 static_cast<unsigned long long>(fs.rejections_total));
  }
  if (have_ls) {
    std::fprintf(out, "link: %llu states, %llu triggers published; %llu delta poses received, %llu accepted, %llu rejected; companion losses %llu\n",
                 static_cast<unsigned long long>(ls.counters.state_published),
                 static_cast<unsigned long long>(ls.counters.triggers_published),
                 static_cast<unsigned long long>(ls.counters.delta_poses_received),
                 static_cast<unsigned long long>(ls.counters.delta_poses_accepted),
                 static_cast<unsigned long long>(ls.counters.rejections.total()),
                 static_cast<unsigned long long>(ls.companion.losses));
  }
  if (error_samples_) {
    std::fprintf(out, "estimate vs truth (1 kHz direct state): position RMS %.3f m (max %.3f), velocity RMS %.3f m/s, yaw RMS %.2f deg\n",
                 rms_p, max_p_, rms_v, rms_yaw * 180.0 / 3.14159265358979);
  }
}

nlohmann::json HealthReporter::report_json(const std::string& board_name, double wall_s) const {
  const double rms_p = error_samples_ ? std::sqrt(sum_p2_ / double(error_samples_)) : 0.0;
  const double rms_v = error_samples_ ? std::sqrt(sum_v2_ / double(error_samples_)) : 0.0;
  const double rms_yaw = error_samples_ ? std::sqrt(sum_yaw2_ / double(error_samples_)) : 0.0;
  nlohmann::json j = {{"board", board_name}, {"wall_s", wall_s}};
  nlohmann::json& threads = j["threads"] = nlohmann::json::object();
  for (const TaskStats* t : tasks_) {
    const TaskFigures f = figures_of(*t);
    const auto& x = f.exec.execution;
    const auto& w = f.deadline.wakeup_latency;
    threads[t->name] = {
        {"steps", t->steps.load()},
        {"exec_us", {{"min", us(x.count ? x.min_ns : 0)}, {"mean", x.mean_ns() * 1e-3}, {"p50", us(x.p50_ns())},
                     {"p99", us(x.p99_ns())}, {"max", us(x.count ? x.max_ns : 0)}}},
        {"wakeup_latency_us", {{"p99", us(w.p99_ns())}, {"max", us(w.count ? w.max_ns : 0)}}},
        {"late_wakeups", f.deadline.late_wakeups},
        {"overruns", f.deadline.overruns},
        {"skipped_periods", f.deadline.skipped_periods},
        {"allocations_after_start", t->audit.allocations()},
        {"allocations_counted", t->audit.counting()},
    };
  }
  FilterStatus fs;
  if (channels_.filter_status.try_read(fs)) {
    nlohmann::json& rejections = j["filter_rejections"] = nlohmann::json::object();
    for (std::size_t r = 0; r < fs.rejections.count.size(); ++r) {
      if (fs.rejections.count[r] != 0) rejections[estimation::rejection_name(estimation::Rejection(r))] = fs.rejections.count[r];
    }
    j["filter"] = {{"cycles", fs.cycles},
                   {"clones", fs.counters.clones_taken},
                   {"delta_pose_updates", fs.counters.delta_pose_updates},
                   {"baro_updates", fs.counters.baro_updates},
                   {"rejections", fs.rejections_total},
                   {"max_slots_now", fs.slot_count}};
  }
  LinkStatus ls;
  if (link_.status().try_read(ls)) {
    j["link"] = {{"delta_poses_received", ls.counters.delta_poses_received},
                 {"delta_poses_accepted", ls.counters.delta_poses_accepted},
                 {"rejected", ls.counters.rejections.total()},
                 {"companion_losses", ls.companion.losses}};
  }
  j["estimate_error"] = {{"samples", error_samples_}, {"rms_position_m", rms_p}, {"max_position_m", max_p_},
                         {"rms_velocity_mps", rms_v}, {"rms_yaw_rad", rms_yaw}};
  return j;
}

}  // namespace navbox::app
