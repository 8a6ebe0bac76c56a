// LrIns: the reference switch composed into the generalized prediction
// (Paper 4 eqs. 19-20). The staged prediction (propagation, clones,
// augmentation, marginalization) is multiplied from the left by the sparse
// switch Jacobian. A PRF target stays a slot: the landmark in the new frame,
// at the origin with the attitude error the frame leaves it (its tilt error:
// the new frame follows its yaw only, see reference_switch.hpp), so its observations keep their
// correlations with the rest (Paper 4 §3.3: an absolute pose measurement).
// The clone a switch into the current pose goes into has no row: it is
// marginalized in the same triangularization. Included by lr_ins.hpp only.
#pragma once

namespace navbox::estimation {

template <typename S, typename Cov>
void LrIns<S, Cov>::add_staged_row(int final_row, S coefficient, int staged_row) {
  auto& pr = cov_.prediction();
  const auto& st = staged_;
  if (staged_row < st.computed_rows) {
    pr.phi.row(final_row).head(st.old_size) += coefficient * st.phi.row(staged_row).head(st.old_size);
    pr.g.row(final_row).head(st.noise_count) += coefficient * st.g.row(staged_row).head(st.noise_count);
  } else {
    pr.phi(final_row, st.copy_from[std::size_t(staged_row - st.computed_rows)]) += coefficient;
  }
}

template <typename S, typename Cov>
void LrIns<S, Cov>::build_switch_rows(const SwitchTransform<double>& t,
                                      const std::array<Slot<double>, kMaxSlots>& next,
                                      const std::array<int, kMaxSlots>& order, int count,
                                      int switch_slot) {
  const auto& st = staged_;
  auto& pr = cov_.prediction();
  const int m = kMainSize + kSlotSize * count;  // count: the slots after the switch, in `order`
  pr.reset(st.old_size, m, m, st.noise_count);
  pr.q.head(st.noise_count) = st.q.head(st.noise_count);
  const int ref_p = slot_index(switch_slot) + kSlotPos;
  const int ref_att = slot_index(switch_slot) + kSlotAtt;
  // A reference held unchanged (a PRF, the pose reference clone) goes to the
  // peak of the triangle before the triangularization: every pose
  // re-expressed relative to it stays triangular.
  if (slot_index(switch_slot) >= st.computed_rows) {
    const int first = slot_index(switch_slot) - st.computed_rows;
    pr.peak_hint_count = kSlotSize;
    for (int a = 0; a < kSlotSize; ++a) pr.peak_hint[std::size_t(a)] = st.copy_from[std::size_t(first + a)];
  }
  const math::Mat3<double> rt = t.r_apply.transpose();
  auto add = [&](int final_row0, const math::Mat3<double>& coef, int staged_row0) {
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        if (coef(a, b) != 0.0) add_staged_row(final_row0 + a, S(coef(a, b)), staged_row0 + b);
      }
    }
  };
  // A pose (position rows p0, attitude rows a0) in the navigation frame.
  auto add_pose = [&](int final_p, int final_a, int staged_p, int staged_a,
                      const math::Vec3<double>& p_nav) {
    add(final_p, rt, staged_p);
    add(final_p, -rt, ref_p);
    add(final_p, rt * math::skew<double>(p_nav - t.p_ref_nav_m) * t.j_att, ref_att);
    add(final_a, rt, staged_a);
    add(final_a, -rt * t.j_att, ref_att);
  };
  add_pose(kPos, kAtt, kPos, kAtt, x_.p_nav_body_m);
  add(kVel, rt, kVel);
  add(kVel, rt * math::skew<double>(x_.v_nav_body_mps) * t.j_att, ref_att);
  add(kAccBias, math::Mat3<double>::Identity(), kAccBias);
  add(kGyroBias, math::Mat3<double>::Identity(), kGyroBias);
  // The kept PRF target among them: its own rows cancel to zero position and
  // an attitude error R^T (I - J) dsigma_ref.
  for (int out = 0; out < count; ++out) {
    const int i = order[std::size_t(out)];
    const int f = slot_index(out), s = slot_index(i);
    add_pose(f + kSlotPos, f + kSlotAtt, s + kSlotPos, s + kSlotAtt, next[std::size_t(i)].pose.p_nav_m);
  }
}

template <typename S, typename Cov>
void LrIns<S, Cov>::apply_switch_to_direct_states(const SwitchTransform<double>& t) {
  x_.p_nav_body_m = t.position(x_.p_nav_body_m);
  x_.v_nav_body_mps = t.vector(x_.v_nav_body_mps);
  x_.q_nav_body = t.orientation(x_.q_nav_body);
  for (int i = 0; i < slot_count_; ++i) {
    auto& pose = slots_[std::size_t(i)].pose;
    pose.p_nav_m = t.position(pose.p_nav_m);
    pose.q_nav = t.orientation(pose.q_nav);
    slots_[std::size_t(i)].p_first_nav_m = t.position(slots_[std::size_t(i)].p_first_nav_m);
  }
  g_nav_ = t.vector(g_nav_);
  f_nav_sum_ = t.vector(f_nav_sum_);  // gravity pseudo-measurement data of the old frame
}

/// The slots after a switch, as indices into next (lead: the slots this
/// prediction computes, taps and augmentation): a PRF target stays, right
/// after the lead slots, so that its rows are triangularized with theirs and
/// the poses re-expressed above it keep their unmixable triples; a pose-clone
/// target goes. Then the switch rows composed onto the staged prediction. A
/// target that is not among the slots refuses the switch: the staged
/// prediction is the prediction.
template <typename S, typename Cov>
void LrIns<S, Cov>::compose_switch(const std::array<Slot<double>, kMaxSlots>& next, int count,
                                   int lead, SwitchLayout& layout) {
  int switch_slot = -1;
  for (int i = 0; i < count; ++i) {
    if (is_switch_target(next[std::size_t(i)])) switch_slot = i;
  }
  if (switch_slot < 0) {
    rejections_.add(Rejection::kUnknownPrf);
    switch_.reset();
    // Fall back to the prediction without switch: move the staged rows over.
    cov_.prediction() = staged_;
    return;
  }
  const SlotPose<double> ref = next[std::size_t(switch_slot)].pose;
  for (int i = 0; i < lead; ++i) {
    if (i != switch_slot) layout.order[std::size_t(layout.kept++)] = i;
  }
  if (switch_->into_prf) {
    layout.reference_out = layout.kept;
    layout.order[std::size_t(layout.kept++)] = switch_slot;
  }
  for (int i = lead; i < count; ++i) {
    if (i != switch_slot) layout.order[std::size_t(layout.kept++)] = i;
  }
  layout.transform = switch_transform<double>(ref, switch_->rotation, g_nav_);
  build_switch_rows(*layout.transform, next, layout.order, layout.kept, switch_slot);
}

/// After the switched prediction: the direct states in the new frame, the
/// switch event, and the frame's landmark (its slot at reference_out, -1 for
/// a switch into the pose) whose position is exact from now on.
template <typename S, typename Cov>
void LrIns<S, Cov>::finish_switch(const SwitchTransform<double>& transform, int reference_out) {
  apply_switch_to_direct_states(transform);
  ++frame_id_;
  ++counters_.switches;
  SwitchEvent e;
  e.t_ns = t_imu_ns_;
  e.frame_id = frame_id_;
  e.into_prf = switch_->into_prf;
  e.landmark = switch_->landmark;
  e.rotation = switch_->rotation;
  e.p_ref_nav_m = transform.p_ref_nav_m.template cast<double>();
  e.r_apply = transform.r_apply.template cast<double>();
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

}  // namespace navbox::estimation
