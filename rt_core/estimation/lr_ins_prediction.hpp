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

template <typename S, typename Cov>
void LrIns<S, Cov>::cycle() {
  if (!initialized_) return;
  int triggers_due = 0;
  for (std::size_t i = 0; i < triggers_.size(); ++i) triggers_due += triggers_.at(i).t_ns <= t_imu_ns_;
  std::array<bool, kMaxSlots> keep{};
  int accepted = 0;
  bool pose_clone = switch_ && switch_->wants_pose_clone();
  // Bounded work per cycle: a PRF augmentation never shares a prediction with
  // a reference switch. It waits one cycle (its clone held, its observation
  // relative to the clone, so the new frame changes nothing in it); one that
  // has waited goes first and the next switch waits a cycle instead, so
  // neither starves. The worst cycle is a switch with a trigger and the
  // updates, not also an augmentation with a PRF drop (tests/wcet).
  const bool switch_ready = switch_ && switch_->ready();
  const bool augmenting = augmentation_ && (!switch_ready || augmentation_->waited);
  const bool switching = switch_ready && !augmenting;
  plan_slots(triggers_due, augmenting, pose_clone, keep, accepted);
  std::array<SlotPose<double>, kMaxClonesPerCycle> tap_pose{};
  std::array<TriggerEvent, kMaxClonesPerCycle> tap_trigger{};
  interval_.reset();
  const std::int64_t t_start_ns = imu_steps_.empty() ? t_imu_ns_ : imu_steps_.at(0).t0_ns;
  const int taps = replay_imu_steps(accepted, pose_clone, tap_pose, tap_trigger);
  const int aug = augmenting ? 1 : 0;
  int survivors = 0;
  for (int i = 0; i < slot_count_; ++i) survivors += keep[std::size_t(i)];

  const int n = cov_.size();
  const int computed = kMainSize + kSlotSize * (taps + aug);
  const int new_size = computed + kSlotSize * survivors;
  const int joint = interval_.joint_size();
  const int noise = joint + kSlotSize * aug;
  auto& pr = switching ? staged_ : cov_.prediction();
  pr.reset(n, new_size, computed, noise);

  interval_.joint_noise(joint_noise_);
  auto jn = joint_noise_.topLeftCorner(joint, joint);
  jn = (S(0.5) * (jn + jn.transpose())).eval();
  if (!math::ud_factorize(jn, joint, joint_u_, joint_d_)) {
    fail_prediction();
    return;
  }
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
  if (options_.first_estimate_jacobians) linearize_at_prior(pr, taps, tap_trigger, t_start_ns);
  dp_since_prediction_m_.setZero();
  dv_since_prediction_mps_.setZero();
  Slot<double> aug_slot;
  if (augmenting) {
    const Slot<double>& z = slots_[std::size_t(augmentation_->clone_slot)];
    const PrfObservation& obs = augmentation_->observation;
    const PrfAugmentation<double> a =
        prf_augmentation<double>(z.pose, extrinsics_, obs.p_cam_prf, obs.q_cam_prf);
    const Mat6<double> l = obs.covariance.llt().matrixL();
    const Mat6<S> tl = (a.t * l).template cast<S>();
    const int base = kMainSize + kSlotSize * taps;
    for (int r = 0; r < kSlotSize; ++r) {
      pr.phi.row(base + r).segment(slot_index(augmentation_->clone_slot), kSlotSize) = a.a.row(r).template cast<S>();
      pr.g.row(base + r).segment(joint, kSlotSize) = tl.row(r);
    }
    pr.q.segment(joint, kSlotSize).setOnes();
    aug_slot.kind = SlotKind::kPrf;
    aug_slot.line = obs.line;
    aug_slot.seq = obs.seq;
    aug_slot.t_ns = z.t_ns;
    aug_slot.landmark = obs.landmark;
    aug_slot.pose = a.prf;
    aug_slot.p_first_nav_m = z.p_first_nav_m + (a.prf.p_nav_m - z.pose.p_nav_m);  // + the lever arm
  }
  int row = computed;
  for (int i = 0; i < slot_count_; ++i) {
    if (!keep[std::size_t(i)]) continue;
    for (int a = 0; a < kSlotSize; ++a) pr.copy_from[std::size_t(row - computed + a)] = slot_index(i) + a;
    row += kSlotSize;
  }

  // New slot order: taps (newest first), augmented PRF, survivors (the order of the rows).
  std::array<Slot<double>, kMaxSlots> next{};
  int count = 0;
  for (int j = taps - 1; j >= 0; --j) {
    Slot<double>& s = next[std::size_t(count++)];
    s.kind = SlotKind::kClone;
    s.line = tap_trigger[std::size_t(j)].line;
    s.seq = tap_trigger[std::size_t(j)].seq;
    s.t_ns = tap_trigger[std::size_t(j)].t_ns;
    s.pose = tap_pose[std::size_t(j)];
    s.p_first_nav_m = s.pose.p_nav_m;
  }
  if (augmenting) next[std::size_t(count++)] = aug_slot;
  for (int i = 0; i < slot_count_; ++i) {
    if (keep[std::size_t(i)]) next[std::size_t(count++)] = slots_[std::size_t(i)];
  }

  std::optional<SwitchTransform<double>> transform;
  int switch_slot = -1;
  // The slots after a switch, as indices into next: a PRF target stays, right
  // after the slots this prediction computes (taps, augmentation), so that its
  // rows are triangularized with theirs and the poses re-expressed above it
  // keep their unmixable triples; a pose-clone target goes.
  std::array<int, kMaxSlots> order{};
  int kept = 0;
  int reference_out = -1;
  SlotPose<double> ref{};
  if (switching) {
    for (int i = 0; i < count; ++i) {
      if (is_switch_target(next[std::size_t(i)])) switch_slot = i;
    }
    if (switch_slot < 0) {
      rejections_.add(Rejection::kUnknownPrf);
      switch_.reset();
      // Fall back to the prediction without switch: move the staged rows over.
      cov_.prediction() = staged_;
    } else {
      ref = next[std::size_t(switch_slot)].pose;
      const int lead = taps + aug;
      for (int i = 0; i < lead; ++i) {
        if (i != switch_slot) order[std::size_t(kept++)] = i;
      }
      if (switch_->into_prf) {
        reference_out = kept;
        order[std::size_t(kept++)] = switch_slot;
      }
      for (int i = lead; i < count; ++i) {
        if (i != switch_slot) order[std::size_t(kept++)] = i;
      }
      transform = switch_transform<double>(ref, switch_->rotation, g_nav_);
      build_switch_rows(*transform, next, order, kept, switch_slot);
    }
  }
  if (!cov_.predict()) {
    fail_prediction();
    return;
  }
  ++counters_.predictions;
  counters_.clones_taken += std::uint64_t(taps - (pose_clone ? 1 : 0));
  if (augmenting) {
    ++counters_.prfs_augmented;
    augmentation_.reset();
  }
  if (pose_clone) switch_->reference_cloned = true;  // the switch is ready for the next cycle
  if (transform) {
    for (int k = 0; k < kept; ++k) slots_[std::size_t(k)] = next[std::size_t(order[std::size_t(k)])];
    slot_count_ = kept;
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
  if (transform) {
    apply_switch_to_direct_states(*transform);
    ++frame_id_;
    ++counters_.switches;
    SwitchEvent e;
    e.t_ns = t_imu_ns_;
    e.frame_id = frame_id_;
    e.into_prf = switch_->into_prf;
    e.landmark = switch_->landmark;
    e.rotation = switch_->rotation;
    e.p_ref_nav_m = transform->p_ref_nav_m.template cast<double>();
    e.r_apply = transform->r_apply.template cast<double>();
    switch_event_ = e;
    reference_landmark_.reset();
    if (reference_out >= 0) {
      reference_landmark_ = switch_->landmark;
      // Its position is exact (zero) from now on: the first estimate is the estimate.
      Slot<double>& r = slots_[std::size_t(reference_out)];
      r.p_first_nav_m = r.pose.p_nav_m;
    }
    switch_.reset();
  }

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
