// LrIns: the filter cycle and its one generalized prediction.
// Included by lr_ins.hpp only.
#pragma once

namespace navbox::estimation {

/// The slot a ready switch goes into: the PRF, or the pose reference clone.
template <typename S, typename Cov>
bool LrIns<S, Cov>::is_switch_target(const Slot<double>& s) const {
  if (!switch_ || !switch_->ready()) return false;
  if (switch_->into_prf) return s.kind == SlotKind::kPrf && s.landmark == switch_->landmark;
  return s.kind == SlotKind::kClone && s.line == kReferenceCloneLine &&
         s.seq == reference_clones_;
}

/// Decides which slots survive this prediction and how many due triggers get
/// a clone. Rules (in this order): clones no source holds are marginalized
/// (a pending augmentation holds its clone, also while it waits);
/// an augmentation in this prediction with both PRF slots taken drops the
/// older PRF (never the switch target, the frame's landmark last); if clone
/// capacity is still short, the oldest clones that are no source's keyframe
/// are evicted; triggers beyond that are refused (kCloneCapacityFull).
/// pose_clone: this prediction also takes the clone a switch into the current
/// pose goes into next cycle; it gets a slot before any trigger, and is
/// refused (with the switch) only if every clone is a keyframe.
template <typename S, typename Cov>
void LrIns<S, Cov>::plan_slots(int triggers_due, bool augmenting, bool& pose_clone,
                               std::array<bool, kMaxSlots>& keep, int& accepted_triggers) {
  int clones = 0, prfs = 0;
  for (int i = 0; i < slot_count_; ++i) {
    const auto& s = slots_[std::size_t(i)];
    keep[std::size_t(i)] = retained(s) || is_switch_target(s) ||
                           (augmentation_ && augmentation_->clone_slot == i);
    if (keep[std::size_t(i)]) (s.kind == SlotKind::kClone ? clones : prfs) += 1;
  }
  // The oldest PRF goes, the frame's own landmark only when it is the only one.
  for (int pass = 0; pass < 2 && augmenting && prfs >= kMaxPrfs; ++pass) {
    for (int i = slot_count_ - 1; i >= 0; --i) {
      const auto& s = slots_[std::size_t(i)];
      const bool reference = pass == 0 && reference_landmark_ == s.landmark;
      if (s.kind == SlotKind::kPrf && keep[std::size_t(i)] && !is_switch_target(s) && !reference) {
        keep[std::size_t(i)] = false;
        --prfs;
        ++counters_.prfs_dropped;
        break;
      }
    }
  }
  const int extra = pose_clone ? 1 : 0;
  const int want = std::min(triggers_due, kMaxClonesPerCycle - extra);
  for (int i = slot_count_ - 1; i >= 0 && clones + want + extra > kMaxClones; --i) {
    const auto& s = slots_[std::size_t(i)];
    if (s.kind != SlotKind::kClone || !keep[std::size_t(i)] || is_switch_target(s)) continue;
    if (augmentation_ && augmentation_->clone_slot == i) continue;
    bool keyframe = false;
    for (int k = 0; k < options_.odometry_sensors; ++k) {
      if (options_.odometry[std::size_t(k)].line != s.line) continue;  // ids are per line
      const auto& h = odometry_holders_[std::size_t(k)];
      for (int f = 0; f < h.keyframe_count; ++f) keyframe |= h.keyframes[std::size_t(f)] == s.seq;
    }
    if (keyframe) continue;
    keep[std::size_t(i)] = false;
    --clones;
    ++counters_.clones_evicted;
  }
  if (clones + extra > kMaxClones) {  // every clone is a keyframe: no room for the reference
    pose_clone = false;
    switch_.reset();
    rejections_.add(Rejection::kCloneCapacityFull);
  }
  accepted_triggers = std::max(0, std::min(want, kMaxClones - clones - (pose_clone ? 1 : 0)));
  for (int i = 0; i < slot_count_; ++i) {
    if (!keep[std::size_t(i)] && slots_[std::size_t(i)].kind == SlotKind::kClone) {
      ++counters_.clones_marginalized;
    }
  }
}

/// Replays the IMU steps of the interval into the accumulated transition and
/// noise, splitting the step that contains a trigger so the clone is exact.
template <typename S, typename Cov>
int LrIns<S, Cov>::replay_imu_steps(int accepted_triggers, bool pose_clone,
                                    std::array<SlotPose<double>, kMaxClonesPerCycle>& poses,
                                    std::array<TriggerEvent, kMaxClonesPerCycle>& triggers) {
  int taps = 0;
  const std::int64_t t_end = t_imu_ns_;
  for (std::size_t k = 0; k < imu_steps_.size(); ++k) {
    const ImuStep& step = imu_steps_.at(k);
    const math::Mat3<double> c = step.x0.q_nav_body.toRotationMatrix();
    const math::Vec3<double> f_nav = c * step.inc.f_body_mps2;
    const math::Mat3<S> c_s = c.template cast<S>();
    const math::Vec3<S> f_nav_s = f_nav.template cast<S>();
    std::int64_t t = step.t0_ns;
    DirectState<double> x = step.x0;
    while (!triggers_.empty() && triggers_.front().t_ns <= step.t1_ns) {
      const TriggerEvent tr = triggers_.front();
      triggers_.pop();
      if (taps >= accepted_triggers || tr.t_ns < t) {
        rejections_.add(Rejection::kCloneCapacityFull);
        continue;
      }
      const double dt1 = double(tr.t_ns - t) * 1e-9;
      const TransitionBlocks<S> phi1 = transition_blocks<S>(c_s, f_nav_s, S(dt1));
      interval_.add_step(phi1, discrete_noise<S>(phi1, gqg_, S(dt1)));
      strapdown_step<double>(x, step.inc, g_nav_, dt1);
      interval_.tap_clone();
      poses[std::size_t(taps)] = SlotPose<double>{x.p_nav_body_m, x.q_nav_body};
      triggers[std::size_t(taps)] = tr;
      ++taps;
      t = tr.t_ns;
    }
    const S dt = S(double(step.t1_ns - t) * 1e-9);
    if (dt > S(0)) {
      const TransitionBlocks<S> phi = transition_blocks<S>(c_s, f_nav_s, dt);
      interval_.add_step(phi, discrete_noise<S>(phi, gqg_, dt));
    }
    const double dt_step = double(step.t1_ns - step.t0_ns) * 1e-9;
    f_nav_sum_ += f_nav * dt_step;
    f_time_sum_s_ += dt_step;
  }
  // Triggers due whose IMU steps were lost (record ring overflow).
  while (!triggers_.empty() && triggers_.front().t_ns <= t_end) {
    triggers_.pop();
    rejections_.add(Rejection::kCloneCapacityFull);
  }
  imu_steps_.clear();
  if (pose_clone && interval_.tap_clone()) {  // the body pose at the end of the interval
    poses[std::size_t(taps)] = SlotPose<double>{x_.p_nav_body_m, x_.q_nav_body};
    TriggerEvent& tr = triggers[std::size_t(taps)];
    tr.line = kReferenceCloneLine;
    tr.seq = ++reference_clones_;
    tr.t_ns = t_end;
    ++taps;
  }
  return taps;
}

/// FEJ: Phi of the interval linearized at the main state's prior instead of
/// its posterior. Only Phi_p,att and Phi_v,att depend on p and v (through the
/// velocity and position increments), so the whole interval's change is
/// -[dp + tau dv]x and -[dv]x for the rows of a pose at tau after the start,
/// dp, dv = posterior minus prior at the start. With it Phi maps the yaw
/// direction [ez x p; ez x v; ez] at the prior onto the one at the end.
template <typename S, typename Cov>
void LrIns<S, Cov>::linearize_at_prior(typename Cov::Prediction& pr, int taps,
                                       const std::array<TriggerEvent, kMaxClonesPerCycle>& tap_trigger,
                                       std::int64_t t_start_ns) {
  const auto position_rows = [&](int row, std::int64_t t_ns) {
    const double tau = double(t_ns - t_start_ns) * 1e-9;
    const math::Mat3<S> e = math::skew<double>(dp_since_prediction_m_ + tau * dv_since_prediction_mps_).template cast<S>();
    pr.phi.template block<3, 3>(row, kAtt) -= e;
  };
  position_rows(kPos, t_imu_ns_);
  pr.phi.template block<3, 3>(kVel, kAtt) -= math::skew<double>(dv_since_prediction_mps_).template cast<S>();
  for (int j = 0; j < taps; ++j) {
    position_rows(kMainSize + kSlotSize * (taps - 1 - j) + kSlotPos, tap_trigger[std::size_t(j)].t_ns);
  }
}

/// The interval's IMU steps and triggers are spent, the covariance is not
/// propagated over them, a pending switch is dropped: counted and latched.
template <typename S, typename Cov>
void LrIns<S, Cov>::fail_prediction() {
  rejections_.add(Rejection::kNumericalFailure);
  prediction_failed_ = true;
  switch_.reset();
}

/// Which slots survive, how many due triggers get a clone, and whether this
/// cycle augments a PRF or composes a reference switch.
/// Bounded work per cycle: a PRF augmentation never shares a prediction with
/// a reference switch. It waits one cycle (its clone held, its observation
/// relative to the clone, so the new frame changes nothing in it); one that
/// has waited goes first and the next switch waits a cycle instead, so
/// neither starves. The worst cycle is a switch with a trigger and the
/// updates, not also an augmentation with a PRF drop (tests/wcet).
template <typename S, typename Cov>
void LrIns<S, Cov>::plan_cycle(CyclePlan& plan) {
  int triggers_due = 0;
  for (std::size_t i = 0; i < triggers_.size(); ++i) triggers_due += triggers_.at(i).t_ns <= t_imu_ns_;
  plan.pose_clone = switch_ && switch_->wants_pose_clone();
  const bool switch_ready = switch_ && switch_->ready();
  plan.augmenting = augmentation_ && (!switch_ready || augmentation_->waited);
  plan.switching = switch_ready && !plan.augmenting;
  plan_slots(triggers_due, plan.augmenting, plan.pose_clone, plan.keep, plan.accepted_triggers);
}

/// Resets the prediction this cycle writes (the staged one before a switch)
/// to its sizes: the computed rows (main state, taps, augmented PRF), then
/// the surviving slots as copies; noise of the interval and the augmentation.
template <typename S, typename Cov>
typename Cov::Prediction& LrIns<S, Cov>::reset_prediction(const CyclePlan& plan) {
  const int aug = plan.augmenting ? 1 : 0;
  int survivors = 0;
  for (int i = 0; i < slot_count_; ++i) survivors += plan.keep[std::size_t(i)];
  const int n = cov_.size();
  const int computed = plan.computed_rows();
  const int new_size = computed + kSlotSize * survivors;
  const int noise = interval_.joint_size() + kSlotSize * aug;
  auto& pr = plan.switching ? staged_ : cov_.prediction();
  pr.reset(n, new_size, computed, noise);
  return pr;
}

/// Phi~ and G~ Q~ of the interval: the transition rows of the main state and
/// the taps, and the UD factor of the joint noise as G~ (its U) and Q~ (its
/// D). False if the joint noise has no UD factor.
template <typename S, typename Cov>
bool LrIns<S, Cov>::write_interval_rows(typename Cov::Prediction& pr, const CyclePlan& plan,
                                        std::int64_t t_start_ns) {
  const int joint = interval_.joint_size();
  const int taps = plan.taps;
  interval_.joint_noise(joint_noise_);
  auto jn = joint_noise_.topLeftCorner(joint, joint);
  jn = (S(0.5) * (jn + jn.transpose())).eval();
  if (!math::ud_factorize(jn, joint, joint_u_, joint_d_)) return false;
  for (int i = 0; i < kMainSize; ++i) {
    pr.phi.row(i).head(kMainSize) = interval_.phi().row(i);
    pr.g.row(i).head(joint) = joint_u_.row(i).head(joint);
  }
  // Taps are in time order in the joint noise; the newest goes next to the main state.
  for (int j = 0; j < taps; ++j) {
    for (int a = 0; a < kSlotSize; ++a) {
      const int row = kMainSize + kSlotSize * (taps - 1 - j) + a;
      const int joint_row = kMainSize + kSlotSize * j + a;
      pr.phi.row(row).head(kMainSize) = interval_.clone_phi(j).row(a);
      pr.g.row(row).head(joint) = joint_u_.row(joint_row).head(joint);
    }
  }
  pr.q.head(joint) = joint_d_.head(joint);
  if (options_.first_estimate_jacobians) linearize_at_prior(pr, taps, plan.tap_trigger, t_start_ns);
  return true;
}

/// The rows of the augmented PRF (after the taps): its pose from the clone it
/// was observed from and the observation, with the observation's noise as
/// unit-weight noise columns after the interval's. Returns the PRF's slot.
template <typename S, typename Cov>
Slot<double> LrIns<S, Cov>::write_augmentation_rows(typename Cov::Prediction& pr, int taps) {
  const int joint = interval_.joint_size();
  const Slot<double>& z = slots_[std::size_t(augmentation_->clone_slot)];
  const PrfObservation& obs = augmentation_->observation;
  const PrfAugmentation<double> a =
      prf_augmentation<double>(z.pose, extrinsics_, obs.p_cam_prf, obs.q_cam_prf);
  const Mat6<double> l = obs.covariance.llt().matrixL();
  const Mat6<S> tl = (a.t * l).template cast<S>();
  const int base = kMainSize + kSlotSize * taps;
  for (int r = 0; r < kSlotSize; ++r) {
    pr.phi.row(base + r).segment(slot_index(augmentation_->clone_slot), kSlotSize) =
        a.a.row(r).template cast<S>();
    pr.g.row(base + r).segment(joint, kSlotSize) = tl.row(r);
  }
  pr.q.segment(joint, kSlotSize).setOnes();
  Slot<double> prf;
  prf.kind = SlotKind::kPrf;
  prf.line = obs.line;
  prf.seq = obs.seq;
  prf.t_ns = z.t_ns;
  prf.landmark = obs.landmark;
  prf.pose = a.prf;
  prf.p_first_nav_m = z.p_first_nav_m + (a.prf.p_nav_m - z.pose.p_nav_m);  // + the lever arm
  return prf;
}

/// The surviving slots' rows are copies of their old states, after the
/// computed rows, in slot order.
template <typename S, typename Cov>
void LrIns<S, Cov>::write_survivor_copies(typename Cov::Prediction& pr, const CyclePlan& plan) {
  const int computed = plan.computed_rows();
  int row = computed;
  for (int i = 0; i < slot_count_; ++i) {
    if (!plan.keep[std::size_t(i)]) continue;
    for (int a = 0; a < kSlotSize; ++a) pr.copy_from[std::size_t(row - computed + a)] = slot_index(i) + a;
    row += kSlotSize;
  }
}

/// The slots after the prediction, in the order of its rows: taps (newest
/// first), augmented PRF, survivors. Returns their number.
template <typename S, typename Cov>
int LrIns<S, Cov>::order_next_slots(const CyclePlan& plan, const Slot<double>& prf,
                                    std::array<Slot<double>, kMaxSlots>& next) const {
  int count = 0;
  for (int j = plan.taps - 1; j >= 0; --j) {
    Slot<double>& s = next[std::size_t(count++)];
    s.kind = SlotKind::kClone;
    s.line = plan.tap_trigger[std::size_t(j)].line;
    s.seq = plan.tap_trigger[std::size_t(j)].seq;
    s.t_ns = plan.tap_trigger[std::size_t(j)].t_ns;
    s.pose = plan.tap_pose[std::size_t(j)];
    s.p_first_nav_m = s.pose.p_nav_m;
  }
  if (plan.augmenting) next[std::size_t(count++)] = prf;
  for (int i = 0; i < slot_count_; ++i) {
    if (plan.keep[std::size_t(i)]) next[std::size_t(count++)] = slots_[std::size_t(i)];
  }
  return count;
}

/// After a successful prediction: its counters, the augmentation and the
/// pose clone done, the slots of `next` (in the switch's order when it
/// switched) taken over, a waiting augmentation's clone found again.
template <typename S, typename Cov>
void LrIns<S, Cov>::adopt_predicted_slots(const CyclePlan& plan,
                                          const std::array<Slot<double>, kMaxSlots>& next,
                                          int count, const SwitchLayout& layout) {
  ++counters_.predictions;
  counters_.clones_taken += std::uint64_t(plan.taps - (plan.pose_clone ? 1 : 0));
  if (plan.augmenting) {
    ++counters_.prfs_augmented;
    augmentation_.reset();
  }
  if (plan.pose_clone) switch_->reference_cloned = true;  // the switch is ready for the next cycle
  if (layout.transform) {
    for (int k = 0; k < layout.kept; ++k) {
      slots_[std::size_t(k)] = next[std::size_t(layout.order[std::size_t(k)])];
    }
    slot_count_ = layout.kept;
  } else {
    slots_ = next;
    slot_count_ = count;
  }
  if (reference_landmark_ && !prf_slot(*reference_landmark_)) reference_landmark_.reset();  // dropped
  t_predicted_ns_ = t_imu_ns_;
  if (augmentation_) {  // waited: its clone (held above) has a new place
    const PrfObservation& obs = augmentation_->observation;
    augmentation_->waited = true;
    if (const auto cs = clone_slot(obs.line, obs.seq)) {
      augmentation_->clone_slot = *cs;
    } else {
      augmentation_.reset();
      rejections_.add(Rejection::kExpiredTrigger);
    }
  }
}

/// One filter cycle: plan, replay the interval, write the generalized
/// prediction (Paper 4 eqs. 5-9; with a switch, eqs. 19-20), predict, take
/// the new slots over, then the gravity and queued measurement updates.
template <typename S, typename Cov>
void LrIns<S, Cov>::cycle() {
  if (!initialized_) return;
  CyclePlan plan;
  plan_cycle(plan);
  interval_.reset();
  const std::int64_t t_start_ns = imu_steps_.empty() ? t_imu_ns_ : imu_steps_.at(0).t0_ns;
  plan.taps =
      replay_imu_steps(plan.accepted_triggers, plan.pose_clone, plan.tap_pose, plan.tap_trigger);
  auto& pr = reset_prediction(plan);
  if (!write_interval_rows(pr, plan, t_start_ns)) {
    fail_prediction();
    return;
  }
  dp_since_prediction_m_.setZero();
  dv_since_prediction_mps_.setZero();
  const Slot<double> prf =
      plan.augmenting ? write_augmentation_rows(pr, plan.taps) : Slot<double>{};
  write_survivor_copies(pr, plan);
  std::array<Slot<double>, kMaxSlots> next{};
  const int count = order_next_slots(plan, prf, next);
  SwitchLayout layout;
  if (plan.switching) compose_switch(next, count, plan.lead_slots(), layout);
  if (!cov_.predict()) {
    fail_prediction();
    return;
  }
  adopt_predicted_slots(plan, next, count, layout);
  if (layout.transform) finish_switch(*layout.transform, layout.reference_out);
  run_updates();
}

}  // namespace navbox::estimation
