// LrIns: initialization, input validation and slot bookkeeping rules.
// Included by lr_ins.hpp only.
#pragma once

namespace navbox::estimation {

template <typename S, typename Cov>
bool LrIns<S, Cov>::initialize(const DirectState<double>& x0, std::int64_t t_ns,
                               const InitialSigmas& sigma) {
  x_ = x0;
  x_.q_nav_body.normalize();
  g_nav_ = math::Vec3<double>(0.0, 0.0, -options_.gravity_mps2);
  Eigen::Matrix<S, kMainSize, 1> var;
  var.template segment<3>(kPos).setConstant(S(sigma.pos_m * sigma.pos_m));
  if (sigma.height_m >= 0.0) var(kPos + 2) = S(sigma.height_m * sigma.height_m);
  var.template segment<3>(kVel).setConstant(S(sigma.vel_mps * sigma.vel_mps));
  var.template segment<3>(kAtt).setConstant(S(sigma.att_rad * sigma.att_rad));
  var.template segment<3>(kAccBias).setConstant(S(sigma.accel_bias_mps2 * sigma.accel_bias_mps2));
  var.template segment<3>(kGyroBias).setConstant(S(sigma.gyro_bias_radps * sigma.gyro_bias_radps));
  if (!cov_.initialize_diagonal(var, kMainSize)) return false;
  t_imu_ns_ = t_predicted_ns_ = t_ns;
  slot_count_ = 0;
  imu_steps_.clear();
  triggers_.clear();
  queue_.clear();
  interval_.reset();
  // A re-initialization starts a fresh filter: no bookkeeping of the old run
  // (trigger lines, keyframe lists, a pending augmentation of a clone slot
  // that no longer exists, a pending switch, the frame id) survives it.
  lines_ = {};
  odometry_holders_ = {};
  prf_holder_ = HolderState{};
  augmentation_.reset();
  switch_.reset();
  reference_landmark_.reset();
  switch_event_.reset();
  frame_id_ = 0;
  cycles_since_gravity_ = 0;
  f_nav_sum_.setZero();
  f_time_sum_s_ = 0.0;
  dp_since_prediction_m_.setZero();
  dv_since_prediction_mps_.setZero();
  initialized_ = true;
  prediction_failed_ = false;
  return true;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::add_imu(const ImuSample& sample) -> Result {
  if (!initialized_) return reject(Rejection::kNotInitialized);
  if (!sample.omega_body_radps.allFinite() || !sample.f_body_mps2.allFinite()) {
    return reject(Rejection::kNonFiniteImu);
  }
  if (!(sample.omega_body_radps.cwiseAbs().maxCoeff() <= options_.imu_max_rate_radps) ||
      !(sample.f_body_mps2.cwiseAbs().maxCoeff() <= options_.imu_max_specific_force_mps2)) {
    return reject(Rejection::kImuOutOfRange);
  }
  if (sample.t_ns <= t_imu_ns_) return reject(Rejection::kTimeBackwards);
  ImuStep step{t_imu_ns_, sample.t_ns, x_,
               corrected_increment<double>(x_, sample.omega_body_radps, sample.f_body_mps2)};
  strapdown_step<double>(x_, step.inc, g_nav_, double(sample.t_ns - t_imu_ns_) * 1e-9);
  t_imu_ns_ = sample.t_ns;
  if (!imu_steps_.push(step)) ++counters_.imu_steps_without_covariance;
  return std::nullopt;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::line_state(std::uint32_t line, bool create) -> LineState* {
  for (auto& l : lines_) {
    if (l.seen && l.line == line) return &l;
  }
  if (!create) return nullptr;
  for (auto& l : lines_) {
    if (!l.seen) {
      l.seen = true;
      l.line = line;
      return &l;
    }
  }
  return nullptr;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::add_trigger(const TriggerEvent& trigger) -> Result {
  if (!initialized_) return reject(Rejection::kNotInitialized);
  // A refused trigger must not take a line record: look up first, create on acceptance.
  LineState* l = line_state(trigger.line, false);
  const bool seen = l != nullptr && l->last_seq != 0;
  if (seen && trigger.seq <= l->last_seq) return reject(Rejection::kDuplicateTrigger);
  if (seen && trigger.t_ns <= l->last_t_ns) return reject(Rejection::kTimeBackwards);
  if (trigger.t_ns <= t_predicted_ns_) return reject(Rejection::kTriggerTooLate);
  if (triggers_.full()) return reject(Rejection::kQueueFull);
  if (l == nullptr) l = line_state(trigger.line, true);
  if (l == nullptr) return reject(Rejection::kUnknownSensor);
  triggers_.push(trigger);
  l->last_seq = trigger.seq;
  l->last_t_ns = trigger.t_ns;
  return std::nullopt;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::enqueue(const Measurement& m) -> Result {
  if (!initialized_) return reject(Rejection::kNotInitialized);
  if (!queue_.push(m)) return reject(Rejection::kQueueFull);
  return std::nullopt;
}

namespace detail {
/// A 6x6 measurement covariance the filter can use: finite, symmetric, SPD.
inline std::optional<Rejection> check_covariance(const Eigen::Matrix<double, 6, 6>& r) {
  if (!r.allFinite()) return Rejection::kNonFiniteMeasurement;
  if ((r - r.transpose()).cwiseAbs().maxCoeff() > 1e-9 * r.diagonal().cwiseAbs().maxCoeff()) {
    return Rejection::kCovarianceNotSpd;
  }
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(r);
  if (llt.info() != Eigen::Success) return Rejection::kCovarianceNotSpd;
  return std::nullopt;
}
}  // namespace detail

template <typename S, typename Cov>
auto LrIns<S, Cov>::add_delta_pose(const DeltaPose& m) -> Result {
  if (!m.p_c1_c2.allFinite() || !m.q_c1_c2.coeffs().allFinite() ||
      std::abs(m.q_c1_c2.norm() - 1.0) > 1e-3) {
    return reject(Rejection::kNonFiniteMeasurement);
  }
  if (auto r = detail::check_covariance(m.covariance)) return reject(*r);
  if (int(m.sensor) >= options_.odometry_sensors ||
      options_.odometry[m.sensor].line != m.line || m.keyframe_count < 0 ||
      m.keyframe_count > DeltaPose::kMaxKeyframes) {
    return reject(Rejection::kUnknownSensor);
  }
  return enqueue(m);
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::add_prf(const PrfObservation& m) -> Result {
  if (!m.p_cam_prf.allFinite() || !m.q_cam_prf.coeffs().allFinite() ||
      std::abs(m.q_cam_prf.norm() - 1.0) > 1e-3) {
    return reject(Rejection::kNonFiniteMeasurement);
  }
  if (auto r = detail::check_covariance(m.covariance)) return reject(*r);
  if (!options_.prf_enabled || m.line != options_.prf_line) return reject(Rejection::kUnknownSensor);
  return enqueue(m);
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::add_baro(const BaroSample& m) -> Result {
  if (!std::isfinite(m.height_m) || !std::isfinite(m.sigma_m)) {
    return reject(Rejection::kNonFiniteMeasurement);
  }
  if (!(m.sigma_m > 0.0)) return reject(Rejection::kCovarianceNotSpd);
  return enqueue(m);
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::request_switch_to_prf(std::uint32_t landmark, SwitchRotation rotation)
    -> Result {
  if (!initialized_) return reject(Rejection::kNotInitialized);
  if (!prf_slot(landmark)) return reject(Rejection::kUnknownPrf);
  switch_ = PendingSwitch{true, landmark, rotation};
  return std::nullopt;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::request_switch_to_current_pose(SwitchRotation rotation) -> Result {
  if (!initialized_) return reject(Rejection::kNotInitialized);
  switch_ = PendingSwitch{false, 0, rotation};
  return std::nullopt;
}

template <typename S, typename Cov>
std::optional<int> LrIns<S, Cov>::prf_slot(std::uint32_t landmark) const {
  for (int i = 0; i < slot_count_; ++i) {
    const auto& s = slots_[std::size_t(i)];
    if (s.kind == SlotKind::kPrf && s.landmark == landmark) return i;
  }
  return std::nullopt;
}

template <typename S, typename Cov>
std::optional<int> LrIns<S, Cov>::clone_slot(std::uint32_t line, std::uint64_t seq) const {
  for (int i = 0; i < slot_count_; ++i) {
    const auto& s = slots_[std::size_t(i)];
    if (s.kind == SlotKind::kClone && s.line == line && s.seq == seq) return i;
  }
  return std::nullopt;
}

template <typename S, typename Cov>
int LrIns<S, Cov>::clone_count() const {
  int n = 0;
  for (int i = 0; i < slot_count_; ++i) n += slots_[std::size_t(i)].kind == SlotKind::kClone;
  return n;
}

template <typename S, typename Cov>
bool LrIns<S, Cov>::trigger_pending(std::uint32_t line, std::uint64_t seq) const {
  for (std::size_t i = 0; i < triggers_.size(); ++i) {
    if (triggers_.at(i).line == line && triggers_.at(i).seq == seq) return true;
  }
  return false;
}

/// Why a measurement's trigger has no clone: never seen (unknown), older than
/// every clone held on the line (too old), or dropped (expired).
template <typename S, typename Cov>
std::optional<Rejection> LrIns<S, Cov>::classify_missing_trigger(std::uint32_t line,
                                                                 std::uint64_t seq) const {
  const LineState* l = nullptr;
  for (const auto& ls : lines_) {
    if (ls.seen && ls.line == line) l = &ls;
  }
  if (l == nullptr || seq > l->last_seq || seq == 0) return Rejection::kUnknownTrigger;
  std::uint64_t oldest = l->last_seq + 1;
  for (int i = 0; i < slot_count_; ++i) {
    const auto& s = slots_[std::size_t(i)];
    if (s.kind == SlotKind::kClone && s.line == line && s.seq < oldest) oldest = s.seq;
  }
  return seq < oldest ? Rejection::kMeasurementTooOld : Rejection::kExpiredTrigger;
}

/// A source holds a clone while the clone is one of its keyframes, or newer
/// than (or equal to) the end of its last measurement and younger than its
/// maximum delay. This is the keyframe bookkeeping of Paper 3 §4.4: clones
/// older than a measurement's end that are not keyframes are released.
template <typename S, typename Cov>
bool LrIns<S, Cov>::holds(const HolderState& h, double max_delay_s, const Slot<double>& s) const {
  for (int k = 0; k < h.keyframe_count; ++k) {
    if (h.keyframes[std::size_t(k)] == s.seq) return true;
  }
  return s.t_ns >= h.last_end_ns && double(t_imu_ns_ - s.t_ns) * 1e-9 <= max_delay_s;
}

template <typename S, typename Cov>
bool LrIns<S, Cov>::retained(const Slot<double>& s) const {
  if (s.kind == SlotKind::kPrf) return true;
  for (int i = 0; i < options_.odometry_sensors; ++i) {
    const auto& o = options_.odometry[std::size_t(i)];
    if (o.line == s.line && holds(odometry_holders_[std::size_t(i)], o.max_delay_s, s)) return true;
  }
  return options_.prf_enabled && options_.prf_line == s.line &&
         holds(prf_holder_, options_.prf_max_delay_s, s);
}

}  // namespace navbox::estimation
