// LrIns: measurement updates and the error-state feedback.
// Included by lr_ins.hpp only.
#pragma once

namespace navbox::estimation {

template <typename S, typename Cov>
void LrIns<S, Cov>::clear_h(int rows) {
  for (int a = 0; a < rows; ++a) h_.row(a).head(cov_.size()).setZero();
}

/// Error-state feedback (Paper 3 §4.4): the estimate corrects the direct state
/// and every slot; the error state is then zero again.
template <typename S, typename Cov>
void LrIns<S, Cov>::apply_correction() {
  const Eigen::Matrix<double, Cov::kCapacity, 1> delta = delta_.template cast<double>();
  x_.p_nav_body_m += delta.template segment<3>(kPos);
  x_.v_nav_body_mps += delta.template segment<3>(kVel);
  dp_since_prediction_m_ += delta.template segment<3>(kPos);
  dv_since_prediction_mps_ += delta.template segment<3>(kVel);
  const math::Vec3<double> datt = delta.template segment<3>(kAtt);
  x_.q_nav_body = (math::quat_from_rotation_vector<double>(datt) * x_.q_nav_body).normalized();
  x_.accel_bias_mps2 += delta.template segment<3>(kAccBias);
  x_.gyro_bias_radps += delta.template segment<3>(kGyroBias);
  for (int i = 0; i < slot_count_; ++i) {
    auto& pose = slots_[std::size_t(i)].pose;
    const int b = slot_index(i);
    pose.p_nav_m += delta.template segment<3>(b + kSlotPos);
    const math::Vec3<double> d = delta.template segment<3>(b + kSlotAtt);
    pose.q_nav = (math::quat_from_rotation_vector<double>(d) * pose.q_nav).normalized();
  }
}

/// p_b - p_a at the linearization point of the slots' attitude Jacobians:
/// the first estimates with FEJ, except against the frame's own landmark
/// (Paper 4 §3.3: an absolute pose measurement), whose pose is known up to the
/// tilt a yaw-only switch leaves: pose and yaw are observable, there is no null
/// space to keep, so its Jacobians are taken at the current estimate.
template <typename S, typename Cov>
math::Vec3<double> LrIns<S, Cov>::linearization_baseline(const Slot<double>& a, const Slot<double>& b) const {
  const bool frame_landmark = b.kind == SlotKind::kPrf && reference_landmark_ == b.landmark;
  if (options_.first_estimate_jacobians && !frame_landmark) return b.p_first_nav_m - a.p_first_nav_m;
  return b.pose.p_nav_m - a.pose.p_nav_m;
}

template <typename S, typename Cov>
math::UpdateResult LrIns<S, Cov>::update(int rows, const Vec6<S>& residual, const Mat6<S>& r,
                                         double gate) {
  delta_.head(cov_.size()).setZero();
  const math::UpdateResult res = math::vector_update(cov_, h_, rows, residual, r, gate, delta_);
  switch (res.status) {
    case math::UpdateStatus::kApplied: apply_correction(); break;
    case math::UpdateStatus::kGateRejected: rejections_.add(Rejection::kGateOutlier); break;
    case math::UpdateStatus::kNoiseNotSpd: rejections_.add(Rejection::kCovarianceNotSpd); break;
    case math::UpdateStatus::kNonFinite: rejections_.add(Rejection::kNonFiniteMeasurement); break;
    case math::UpdateStatus::kNumericalFailure: rejections_.add(Rejection::kNumericalFailure); break;
  }
  return res;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::process(const Measurement& m) -> Outcome {
  if (const auto* d = std::get_if<DeltaPose>(&m)) return process_delta_pose(*d);
  if (const auto* p = std::get_if<PrfObservation>(&m)) return process_prf(*p);
  return process_baro(std::get<BaroSample>(m));
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::process_delta_pose(const DeltaPose& m) -> Outcome {
  const auto c1 = clone_slot(m.line, m.seq_start);
  const auto c2 = clone_slot(m.line, m.seq_end);
  if (!c1 || !c2) {
    if (trigger_pending(m.line, m.seq_start) || trigger_pending(m.line, m.seq_end)) {
      return Outcome::kWait;
    }
    rejections_.add(*classify_missing_trigger(m.line, c1 ? m.seq_end : m.seq_start));
    return Outcome::kRejected;
  }
  // The source's keyframe list is its bookkeeping, accepted or not.
  HolderState& h = odometry_holders_[m.sensor];
  h.last_end_ns = std::max(h.last_end_ns, slots_[std::size_t(*c2)].t_ns);
  h.keyframe_count = m.keyframe_count;
  h.keyframes = m.keyframes;
  const Slot<double>& s1 = slots_[std::size_t(*c1)];
  const Slot<double>& s2 = slots_[std::size_t(*c2)];
  const TwoSlotModel<double> model = delta_pose_model<double>(
      s1.pose, s2.pose, extrinsics_, m.p_c1_c2, m.q_c1_c2, linearization_baseline(s1, s2));
  clear_h(6);
  h_.template block<6, 6>(0, slot_index(*c1)) = model.h_first.template cast<S>();
  h_.template block<6, 6>(0, slot_index(*c2)) += model.h_second.template cast<S>();
  const auto res = update(6, model.residual.template cast<S>(), m.covariance.cast<S>(), options_.gate_chi2_6);
  if (res.status != math::UpdateStatus::kApplied) return Outcome::kRejected;
  ++counters_.delta_pose_updates;
  return Outcome::kApplied;
}

template <typename S, typename Cov>
auto LrIns<S, Cov>::process_prf(const PrfObservation& m) -> Outcome {
  const auto cz = clone_slot(m.line, m.seq);
  if (!cz) {
    if (trigger_pending(m.line, m.seq)) return Outcome::kWait;
    rejections_.add(*classify_missing_trigger(m.line, m.seq));
    return Outcome::kRejected;
  }
  prf_holder_.last_end_ns = std::max(prf_holder_.last_end_ns, slots_[std::size_t(*cz)].t_ns);
  const auto prf = prf_slot(m.landmark);
  if (!prf) {
    // First sighting: augment the PRF inside the next prediction (eqs. 16-17).
    if (augmentation_) return Outcome::kWait;
    augmentation_ = PendingAugmentation{m, *cz};
    return Outcome::kApplied;
  }
  const Slot<double>& sz = slots_[std::size_t(*cz)];
  const Slot<double>& sp = slots_[std::size_t(*prf)];
  const TwoSlotModel<double> model = prf_pose_model<double>(sz.pose, sp.pose, extrinsics_, m.p_cam_prf,
                                                           m.q_cam_prf, linearization_baseline(sz, sp));
  clear_h(6);
  h_.template block<6, 6>(0, slot_index(*cz)) = model.h_first.template cast<S>();
  h_.template block<6, 6>(0, slot_index(*prf)) = model.h_second.template cast<S>();
  const auto res = update(6, model.residual.template cast<S>(), m.covariance.cast<S>(), options_.gate_chi2_6);
  if (res.status != math::UpdateStatus::kApplied) return Outcome::kRejected;
  ++(reference_landmark_ == m.landmark ? counters_.reference_prf_updates : counters_.prf_updates);
  return Outcome::kApplied;
}

/// Barometric height: z of the initial navigation frame. After a reference
/// switch the frame's height datum is an estimate the filter does not carry,
/// so the barometer is refused there (kBaroFrameUnreferenced).
template <typename S, typename Cov>
auto LrIns<S, Cov>::process_baro(const BaroSample& m) -> Outcome {
  if (frame_id_ != 0) {
    rejections_.add(Rejection::kBaroFrameUnreferenced);
    return Outcome::kRejected;
  }
  clear_h(1);
  h_(0, kPos + 2) = S(1);
  Vec6<S> residual = Vec6<S>::Zero();
  residual(0) = S(m.height_m - x_.p_nav_body_m.z());
  Mat6<S> r = Mat6<S>::Identity();
  r(0, 0) = S(m.sigma_m * m.sigma_m);
  const auto res = update(1, residual, r, options_.gate_chi2_1);
  if (res.status != math::UpdateStatus::kApplied) return Outcome::kRejected;
  ++counters_.baro_updates;
  return Outcome::kApplied;
}

/// Gravity pseudo-measurement (eq. 43) from the mean specific force in the
/// navigation frame since the last one. Its variance grows with the
/// non-gravity specific force |C f + g|, and it is skipped above
/// gravity_max_accel_mps2, so it only counts near hover.
template <typename S, typename Cov>
void LrIns<S, Cov>::gravity_update() {
  if (!(f_time_sum_s_ > 0.0)) return;
  const math::Vec3<double> f_nav = f_nav_sum_ / f_time_sum_s_;
  f_nav_sum_.setZero();
  f_time_sum_s_ = 0.0;
  const GravityModel<double> model = gravity_model<double>(x_.q_nav_body, f_nav, g_nav_);
  if (!(model.residual.norm() <= options_.gravity_max_accel_mps2)) return;
  // Only the rows across gravity: the row along it of -[g]x is zero, so it
  // would only tell the accelerometer bias from the vertical acceleration,
  // which is time-correlated flight motion, not white noise.
  const Eigen::Matrix<double, 2, 3> rows = across_gravity<double>(g_nav_);
  clear_h(2);
  h_.template block<2, 3>(0, kAtt) = (rows * model.h_att).template cast<S>();
  h_.template block<2, 3>(0, kAccBias) = (rows * model.h_accel_bias).template cast<S>();
  Vec6<S> residual = Vec6<S>::Zero();
  residual.template head<2>() = (rows * model.residual).template cast<S>();
  const S sigma0 = S(options_.gravity_sigma_mps2);
  Mat6<S> r = Mat6<S>::Identity();
  r.template topLeftCorner<2, 2>() =
      (sigma0 * sigma0 + S(model.residual.squaredNorm())) * Eigen::Matrix<S, 2, 2>::Identity();
  if (update(2, residual, r, options_.gate_chi2_2).status == math::UpdateStatus::kApplied) {
    ++counters_.gravity_updates;
  }
}

/// The updates of a cycle: the gravity pseudo-measurement every
/// gravity_every_cycles, then at most max_updates_per_cycle queued
/// measurements in order (one that must wait goes back to the queue's end).
template <typename S, typename Cov>
void LrIns<S, Cov>::run_updates() {
  if (options_.gravity_enabled && ++cycles_since_gravity_ >= options_.gravity_every_cycles) {
    gravity_update();
    cycles_since_gravity_ = 0;
  }
  int applied = 0;
  const std::size_t queued = queue_.size();
  for (std::size_t k = 0; k < queued && applied < options_.max_updates_per_cycle; ++k) {
    const Measurement m = queue_.front();
    queue_.pop();
    const Outcome o = process(m);
    if (o == Outcome::kWait) queue_.push(m);
    applied += o == Outcome::kApplied;
  }
}

}  // namespace navbox::estimation
