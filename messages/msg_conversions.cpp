#include "messages/msg_conversions.hpp"

#include <algorithm>

namespace navbox::link {

namespace {

void put(double (&out)[3], const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) out[i] = v(i);
}
Eigen::Vector3d get(const double (&in)[3]) { return {in[0], in[1], in[2]}; }

void put(double (&out)[4], const Eigen::Quaterniond& q) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
Eigen::Quaterniond get(const double (&in)[4]) { return {in[0], in[1], in[2], in[3]}; }

void put(double (&out)[36], const Eigen::Matrix<double, 6, 6>& c) {
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) out[6 * r + k] = c(r, k);
}
Eigen::Matrix<double, 6, 6> get(const double (&in)[36]) {
  Eigen::Matrix<double, 6, 6> c;
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) c(r, k) = in[6 * r + k];
  return c;
}

template <std::size_t N>
void put_name(char (&out)[N], const std::array<char, kHealthNameLength>& name) {
  static_assert(N == kHealthNameLength);
  std::copy(name.begin(), name.end(), out);
  out[N - 1] = '\0';
}
template <std::size_t N>
void get_name(std::array<char, kHealthNameLength>& name, const char (&in)[N]) {
  static_assert(N == kHealthNameLength);
  std::copy(in, in + N, name.begin());
  name[N - 1] = '\0';
}

}  // namespace

DeltaPoseMsg to_msg(const estimation::DeltaPose& d) {
  DeltaPoseMsg m{};
  m.sensor = d.sensor;
  m.line = d.line;
  m.seq_start = d.seq_start;
  m.seq_end = d.seq_end;
  put(m.p_c1_c2_m, d.p_c1_c2);
  put(m.q_c1_c2, d.q_c1_c2);
  put(m.covariance, d.covariance);
  for (std::size_t i = 0; i < d.keyframes.size(); ++i) m.keyframes[i] = d.keyframes[i];
  m.keyframe_count = d.keyframe_count;
  return m;
}

estimation::DeltaPose from_msg(const DeltaPoseMsg& m) {
  estimation::DeltaPose d;
  d.sensor = m.sensor;
  d.line = m.line;
  d.seq_start = m.seq_start;
  d.seq_end = m.seq_end;
  d.p_c1_c2 = get(m.p_c1_c2_m);
  d.q_c1_c2 = get(m.q_c1_c2);
  d.covariance = get(m.covariance);
  for (std::size_t i = 0; i < d.keyframes.size(); ++i) d.keyframes[i] = m.keyframes[i];
  d.keyframe_count = m.keyframe_count;
  return d;
}

PrfObservationMsg to_msg(const estimation::PrfObservation& o) {
  PrfObservationMsg m{};
  m.landmark = o.landmark;
  m.line = o.line;
  m.seq = o.seq;
  put(m.p_cam_prf_m, o.p_cam_prf);
  put(m.q_cam_prf, o.q_cam_prf);
  put(m.covariance, o.covariance);
  return m;
}

estimation::PrfObservation from_msg(const PrfObservationMsg& m) {
  estimation::PrfObservation o;
  o.landmark = m.landmark;
  o.line = m.line;
  o.seq = m.seq;
  o.p_cam_prf = get(m.p_cam_prf_m);
  o.q_cam_prf = get(m.q_cam_prf);
  o.covariance = get(m.covariance);
  return o;
}

TriggerEventMsg to_msg(const estimation::TriggerEvent& t) { return {t.line, t.seq, t.t_ns}; }

estimation::TriggerEvent from_msg(const TriggerEventMsg& m) { return {m.line, m.seq, m.t_ns}; }

StateEstimateMsg to_msg(const StateEstimate& s) {
  StateEstimateMsg m{};
  m.t_ns = s.t_ns;
  m.reference_id = s.reference_id;
  put(m.p_nav_body_m, s.p_nav_body_m);
  put(m.v_nav_body_mps, s.v_nav_body_mps);
  put(m.q_nav_body, s.q_nav_body);
  put(m.accel_bias_mps2, s.accel_bias_mps2);
  put(m.gyro_bias_radps, s.gyro_bias_radps);
  put(m.position_variance_m2, s.position_variance_m2);
  put(m.velocity_variance_m2ps2, s.velocity_variance_m2ps2);
  put(m.attitude_variance_rad2, s.attitude_variance_rad2);
  m.filter_size = s.filter_size;
  return m;
}

StateEstimate from_msg(const StateEstimateMsg& m) {
  StateEstimate s;
  s.t_ns = m.t_ns;
  s.reference_id = m.reference_id;
  s.p_nav_body_m = get(m.p_nav_body_m);
  s.v_nav_body_mps = get(m.v_nav_body_mps);
  s.q_nav_body = get(m.q_nav_body);
  s.accel_bias_mps2 = get(m.accel_bias_mps2);
  s.gyro_bias_radps = get(m.gyro_bias_radps);
  s.position_variance_m2 = get(m.position_variance_m2);
  s.velocity_variance_m2ps2 = get(m.velocity_variance_m2ps2);
  s.attitude_variance_rad2 = get(m.attitude_variance_rad2);
  s.filter_size = m.filter_size;
  return s;
}

SimCameraPoseMsg to_msg(const SimCameraPose& c) {
  SimCameraPoseMsg m{};
  m.line = c.line;
  m.seq = c.seq;
  m.t_ns = c.t_ns;
  put(m.p_nav_cam_m, c.p_nav_cam_m);
  put(m.q_nav_cam, c.q_nav_cam);
  return m;
}

SimCameraPose from_msg(const SimCameraPoseMsg& m) {
  SimCameraPose c;
  c.line = m.line;
  c.seq = m.seq;
  c.t_ns = m.t_ns;
  c.p_nav_cam_m = get(m.p_nav_cam_m);
  c.q_nav_cam = get(m.q_nav_cam);
  return c;
}

HealthMsg to_msg(const Health& h, const LinkRejectionCounters& link_rejections) {
  constexpr std::size_t kFilterSlots = sizeof(HealthMsg::filter_rejections) / sizeof(std::uint64_t);
  constexpr std::size_t kLinkSlots = sizeof(HealthMsg::link_rejections) / sizeof(std::uint64_t);
  static_assert(std::size(HealthMsg{}.threads) == kMaxHealthThreads);
  static_assert(std::size(HealthMsg{}.queues) == kMaxHealthQueues);
  static_assert(std::size_t(estimation::Rejection::kCount) <= kFilterSlots);
  static_assert(std::size_t(LinkRejection::kCount) <= kLinkSlots);

  HealthMsg m{};
  m.t_ns = h.t_ns;
  m.thread_count = std::min<std::uint32_t>(h.thread_count, kMaxHealthThreads);
  for (std::size_t i = 0; i < m.thread_count; ++i) {
    const ThreadHealth& t = h.threads[i];
    put_name(m.threads[i].name, t.name);
    m.threads[i].rate_hz = t.rate_hz;
    m.threads[i].deadline_misses = t.deadline_misses;
    m.threads[i].exec_max_us = t.exec_max_us;
    m.threads[i].exec_p99_us = t.exec_p99_us;
  }
  m.queue_count = std::min<std::uint32_t>(h.queue_count, kMaxHealthQueues);
  for (std::size_t i = 0; i < m.queue_count; ++i) {
    const QueueHealth& q = h.queues[i];
    put_name(m.queues[i].name, q.name);
    m.queues[i].depth = q.depth;
    m.queues[i].capacity = q.capacity;
    m.queues[i].drops = q.drops;
  }
  m.filter_rejection_count = std::uint32_t(estimation::Rejection::kCount);
  for (std::size_t i = 0; i < m.filter_rejection_count; ++i) {
    m.filter_rejections[i] = h.filter_rejections.count[i];
  }
  m.link_rejection_count = std::uint32_t(LinkRejection::kCount);
  for (std::size_t i = 0; i < m.link_rejection_count; ++i) {
    m.link_rejections[i] = link_rejections.count[i];
  }
  return m;
}

Health from_msg(const HealthMsg& m, LinkRejectionCounters* link_rejections) {
  Health h;
  h.t_ns = m.t_ns;
  h.thread_count = std::min<std::uint32_t>(m.thread_count, kMaxHealthThreads);
  for (std::size_t i = 0; i < h.thread_count; ++i) {
    ThreadHealth& t = h.threads[i];
    get_name(t.name, m.threads[i].name);
    t.rate_hz = m.threads[i].rate_hz;
    t.deadline_misses = m.threads[i].deadline_misses;
    t.exec_max_us = m.threads[i].exec_max_us;
    t.exec_p99_us = m.threads[i].exec_p99_us;
  }
  h.queue_count = std::min<std::uint32_t>(m.queue_count, kMaxHealthQueues);
  for (std::size_t i = 0; i < h.queue_count; ++i) {
    QueueHealth& q = h.queues[i];
    get_name(q.name, m.queues[i].name);
    q.depth = m.queues[i].depth;
    q.capacity = m.queues[i].capacity;
    q.drops = m.queues[i].drops;
  }
  const std::size_t n_filter =
      std::min<std::size_t>(m.filter_rejection_count, std::size_t(estimation::Rejection::kCount));
  for (std::size_t i = 0; i < n_filter; ++i) h.filter_rejections.count[i] = m.filter_rejections[i];
  if (link_rejections != nullptr) {
    *link_rejections = {};
    const std::size_t n_link =
        std::min<std::size_t>(m.link_rejection_count, std::size_t(LinkRejection::kCount));
    for (std::size_t i = 0; i < n_link; ++i) link_rejections->count[i] = m.link_rejections[i];
  }
  return h;
}

}  // namespace navbox::link
