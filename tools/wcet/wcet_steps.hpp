// The RT steps whose execution time navbox-wcet reports, each prepared in its
// worst case at full capacity. A step is restored from a saved filter state
// (untimed), run (timed: only what the RT thread does), and verified: a step
// that did not do what its name says (no clone taken, an update gated out,
// a refused input) fails the report instead of timing a no-op.
// In this filter every structural operation is part of the one generalized
// prediction (Paper 4 eqs. 5-9), so clone, marginalization, augmentation and
// switch are timed as the filter cycle whose prediction contains them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tools/wcet/wcet_rig.hpp"

namespace navbox::wcet {

class Step {
 public:
  Step(std::string name, std::string what) : name_(std::move(name)), what_(std::move(what)) {}
  virtual ~Step() = default;
  Step(const Step&) = delete;
  Step& operator=(const Step&) = delete;

  virtual void restore() = 0;  ///< untimed: back to the prepared state
  virtual void run() = 0;      ///< timed
  /// Untimed (--cold-split): the step once on a second copy of its prepared
  /// state, elsewhere in memory. After a cache flush this brings the code
  /// (and the inputs) back into the caches but not the state run() uses.
  virtual void run_on_a_copy() = 0;
  /// Empty when the last run did what the step claims, else why not.
  [[nodiscard]] virtual std::string verify() const = 0;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& what() const { return what_; }

 private:
  std::string name_, what_;
};

/// Counter increments a step must produce (every other counter must not move).
struct ExpectedEffect {
  estimation::LrInsCounters counters;
  int slots = estimation::kMaxSlots;
  int states = estimation::kStateCapacity;
};

/// Inputs fed inside the timed section, in this order, then cycle().
struct StepInputs {
  std::vector<estimation::ImuSample> imu;
  std::optional<estimation::TriggerEvent> trigger;
  std::vector<estimation::DeltaPose> delta_poses;
  /// Landmark of a full-rotation switch into its PRF, requested in the timed
  /// section (a switch into the pose is requested a cycle before: untimed).
  std::optional<std::uint32_t> switch_to_prf;
  bool cycle = true;
};

template <typename S, typename Cov>
class FilterStep final : public Step {
 public:
  using Filter = estimation::LrIns<S, Cov>;
  FilterStep(std::string name, std::string what, FilterState<S, Cov> prepared, StepInputs inputs,
             ExpectedEffect expected)
      : Step(std::move(name), std::move(what)),
        saved_(std::move(prepared.filter)),
        work_(std::make_unique<Filter>(*saved_)),
        inputs_(std::move(inputs)),
        expected_(expected) {}

  void restore() override {
    *work_ = *saved_;
    refused_ = 0;
  }

  void run_on_a_copy() override {
    *copy_ = *saved_;
    std::swap(work_, copy_);
    run();
    std::swap(work_, copy_);
    refused_ = 0;
  }

  void run() override {
    Filter& f = *work_;
    for (const auto& s : inputs_.imu) refused_ += f.add_imu(s).has_value();
    if (inputs_.trigger) refused_ += f.add_trigger(*inputs_.trigger).has_value();
    for (const auto& d : inputs_.delta_poses) refused_ += f.add_delta_pose(d).has_value();
    if (inputs_.switch_to_prf) {
      refused_ += f.request_switch_to_prf(*inputs_.switch_to_prf, estimation::SwitchRotation::kFull)
                      .has_value();
    }
    if (inputs_.cycle) f.cycle();
  }

  [[nodiscard]] std::string verify() const override {
    const Filter& f = *work_;
    std::string why;
    if (refused_ != 0) why += std::to_string(refused_) + " input(s) refused; ";
    if (f.rejections().total() != saved_->rejections().total())
      why += "the filter counted rejections; ";
    const auto& a = saved_->counters();
    const auto& b = f.counters();
    const auto& e = expected_.counters;
    auto check = [&](const char* field, std::uint64_t before, std::uint64_t after,
                     std::uint64_t want) {
      if (after - before != want) {
        why += std::string(field) + " +" + std::to_string(after - before) + " (expected +" +
               std::to_string(want) + "); ";
      }
    };
    check("predictions", a.predictions, b.predictions, e.predictions);
    check("clones_taken", a.clones_taken, b.clones_taken, e.clones_taken);
    check("clones_marginalized", a.clones_marginalized, b.clones_marginalized,
          e.clones_marginalized);
    check("clones_evicted", a.clones_evicted, b.clones_evicted, e.clones_evicted);
    check("prfs_augmented", a.prfs_augmented, b.prfs_augmented, e.prfs_augmented);
    check("prfs_dropped", a.prfs_dropped, b.prfs_dropped, e.prfs_dropped);
    check("switches", a.switches, b.switches, e.switches);
    check("delta_pose_updates", a.delta_pose_updates, b.delta_pose_updates, e.delta_pose_updates);
    check("prf_updates", a.prf_updates, b.prf_updates, e.prf_updates);
    check("imu_steps_without_covariance", a.imu_steps_without_covariance,
          b.imu_steps_without_covariance, e.imu_steps_without_covariance);
    if (f.slot_count() != expected_.slots) {
      why += "slots " + std::to_string(f.slot_count()) + " (expected " +
             std::to_string(expected_.slots) + "); ";
    }
    if (f.covariance().size() != expected_.states) {
      why += "states " + std::to_string(f.covariance().size()) + " (expected " +
             std::to_string(expected_.states) + "); ";
    }
    if (!inputs_.imu.empty() && f.time_ns() != inputs_.imu.back().t_ns)
      why += "IMU time did not advance; ";
    return why;
  }

 private:
  std::unique_ptr<Filter> saved_, work_, copy_ = std::make_unique<Filter>(*saved_);
  StepInputs inputs_;
  ExpectedEffect expected_;
  int refused_ = 0;
};

/// The 6-D delta-pose update on the filter's full-capacity factor, as the
/// filter's update path runs it (model and Jacobians, H rows, decorrelation
/// of R, Mahalanobis gate, six scalar Bierman updates): LrIns keeps that path
/// private, so it is driven here through the same public functions
/// (delta_pose_model, math::vector_update). The feedback of the correction
/// into the direct state and the 14 slot poses is not in this step; it is in
/// worst_cycle, which runs two delta-pose updates through the filter itself.
template <typename S, typename Cov>
class DeltaPoseUpdateStep final : public Step {
 public:
  using Filter = estimation::LrIns<S, Cov>;

  DeltaPoseUpdateStep(std::string name, std::string what, const WcetRig<S, Cov>& rig,
                      const Filter& f, std::uint64_t seq1, std::uint64_t seq2)
      : Step(std::move(name), std::move(what)),
        saved_(std::make_unique<Cov>(f.covariance())),
        work_(std::make_unique<Cov>(f.covariance())),
        h_(std::make_unique<math::MeasurementRows<S, Cov::kCapacity>>()),
        delta_(std::make_unique<Eigen::Matrix<S, Cov::kCapacity, 1>>()),
        measurement_(rig.delta_pose(f, seq1, seq2, {seq1})),
        gate_(rig.options().gate_chi2_6) {
    slot1_ = *f.clone_slot(WcetRig<S, Cov>::kLine, seq1);
    slot2_ = *f.clone_slot(WcetRig<S, Cov>::kLine, seq2);
    pose1_ = f.slot(slot1_).pose;
    pose2_ = f.slot(slot2_).pose;
    extrinsics_.p_body_cam_m = rig.options().camera.p_body_cam;
    extrinsics_.c_body_cam = rig.options().camera.q_body_cam.toRotationMatrix();
    h_->setZero();
  }

  void restore() override {
    *work_ = *saved_;
    status_ = math::UpdateStatus::kNumericalFailure;
  }

  void run_on_a_copy() override {
    *copy_ = *saved_;
    std::swap(work_, copy_);
    run();
    std::swap(work_, copy_);
    status_ = math::UpdateStatus::kNumericalFailure;
  }

  void run() override {
    const auto model = estimation::delta_pose_model<double>(
        pose1_, pose2_, extrinsics_, measurement_.p_c1_c2, measurement_.q_c1_c2);
    const int n = work_->size();
    for (int a = 0; a < 6; ++a) h_->row(a).head(n).setZero();
    h_->template block<6, 6>(0, estimation::slot_index(slot1_)) = model.h_first.template cast<S>();
    h_->template block<6, 6>(0, estimation::slot_index(slot2_)) +=
        model.h_second.template cast<S>();
    delta_->head(n).setZero();
    status_ = math::vector_update(
                  *work_, *h_, 6, Eigen::Matrix<S, 6, 1>(model.residual.template cast<S>()),
                  Eigen::Matrix<S, 6, 6>(measurement_.covariance.cast<S>()), gate_, *delta_)
                  .status;
  }

  [[nodiscard]] std::string verify() const override {
    return status_ == math::UpdateStatus::kApplied ? std::string()
                                                   : std::string("update not applied; ");
  }

 private:
  std::unique_ptr<Cov> saved_, work_, copy_ = std::make_unique<Cov>(*saved_);
  std::unique_ptr<math::MeasurementRows<S, Cov::kCapacity>> h_;
  std::unique_ptr<Eigen::Matrix<S, Cov::kCapacity, 1>> delta_;
  estimation::DeltaPose measurement_;
  double gate_;
  int slot1_ = 0, slot2_ = 0;
  estimation::SlotPose<double> pose1_, pose2_;
  estimation::Extrinsics<double> extrinsics_;
  math::UpdateStatus status_ = math::UpdateStatus::kNumericalFailure;
};

/// Every step in its worst case (see the file comments and wcet_rig.hpp).
template <typename S, typename Cov>
std::vector<std::unique_ptr<Step>> make_steps(const WcetRig<S, Cov>& rig) {
  using Rig = WcetRig<S, Cov>;
  using State = FilterState<S, Cov>;
  const int k = rig.imu_per_cycle();
  const State clones_at_peak = rig.full_capacity(SlotOrder::kClonesAtPeak);
  const State prfs_at_peak = rig.full_capacity(SlotOrder::kPrfsAtPeak);
  std::vector<std::unique_ptr<Step>> steps;
  auto add = [&](const char* name, const char* what, State st, StepInputs in, ExpectedEffect e) {
    steps.push_back(
        std::make_unique<FilterStep<S, Cov>>(name, what, std::move(st), std::move(in), e));
  };

  {  // strapdown: one IMU sample (strapdown step and its record for the prediction)
    State st = clones_at_peak.copy();
    StepInputs in;
    in.imu.push_back(rig.imu_sample(st.filter->time_ns() + kImuPeriodNs));
    in.cycle = false;
    add("strapdown",
        "one add_imu at 1 kHz: validation, bias correction, strapdown (eqs. 19-26), IMU record",
        std::move(st), std::move(in), ExpectedEffect{});
  }
  {
    State st = clones_at_peak.copy();
    rig.feed_imu(*st.filter, k);
    ExpectedEffect e;
    e.counters.predictions = 1;
    add("prediction_full",
        "plain cycle at 99 states: IMU replay into Phi and Q, joint noise UD, generalized "
        "prediction",
        std::move(st), StepInputs{}, e);
  }
  {
    State st = clones_at_peak.copy();
    rig.feed_imu(*st.filter, k);
    Rig::require(st.filter->add_trigger(rig.trigger_inside(st, k / 2)), "trigger");
    ++st.next_seq;
    ExpectedEffect e;
    e.counters.predictions = 1;
    e.counters.clones_taken = 1;
    e.counters.clones_evicted = 1;
    e.counters.clones_marginalized = 1;
    add("clone_in_prediction",
        "cycle with a trigger inside the interval at 99 states: exact clone, oldest clone (peak of "
        "the triangle) evicted",
        std::move(st), StepInputs{}, e);
  }
  {
    State st = clones_at_peak.copy();
    const auto& f = *st.filter;
    const std::uint64_t oldest = Rig::oldest_clone_seq(f);
    const std::uint64_t next = Rig::clone_seq(f, f.clone_count() - 2);
    Rig::require(st.filter->add_delta_pose(rig.delta_pose(f, oldest, next, {next})), "delta pose");
    rig.cycle(st, false);  // applies it; the keyframe list now releases the oldest clone
    rig.feed_imu(*st.filter, k);
    ExpectedEffect e;
    e.counters.predictions = 1;
    e.counters.clones_marginalized = 1;
    e.slots = estimation::kMaxSlots - 1;
    e.states = estimation::kStateCapacity - estimation::kSlotSize;
    add("marginalize",
        "cycle at 99 states that marginalizes the oldest clone (peak of the triangle)",
        std::move(st), StepInputs{}, e);
  }
  {
    const auto& f = *clones_at_peak.filter;
    steps.push_back(std::make_unique<DeltaPoseUpdateStep<S, Cov>>(
        "delta_pose_update",
        "6-D keyframe delta pose at 99 states: model, decorrelation, gate, 6 Bierman updates "
        "(feedback not included)",
        rig, f, Rig::clone_seq(f, 1), Rig::clone_seq(f, 0)));
  }
  {
    State st = prfs_at_peak.copy();
    Rig::require(st.filter->add_prf(rig.prf_observation(*st.filter, 3, Rig::newest_clone_seq(st))),
                 "PRF sighting");
    rig.cycle(st, false);  // queues the augmentation
    rig.feed_imu(*st.filter, k);
    ExpectedEffect e;
    e.counters.predictions = 1;
    e.counters.prfs_augmented = 1;
    e.counters.prfs_dropped = 1;
    add("prf_augmentation",
        "cycle at 99 states that augments a PRF (T R T^T noise) and drops the PRF at the peak",
        std::move(st), StepInputs{}, e);
  }
  {
    State st = prfs_at_peak.copy();
    rig.feed_imu(*st.filter, k);
    StepInputs in;
    in.switch_to_prf = 1;
    ExpectedEffect e;
    e.counters.predictions = 1;
    e.counters.switches = 1;
    e.slots = estimation::kMaxSlots;
    e.states = estimation::kStateCapacity;
    add("reference_switch",
        "cycle at 99 states with a full-rotation switch into a PRF (eqs. 19-20; the target PRF "
        "stays, the frame's landmark at the origin)",
        std::move(st), std::move(in), e);
  }
  {
    State st = prfs_at_peak.copy();
    Rig::require(st.filter->request_switch_to_current_pose(estimation::SwitchRotation::kFull),
                 "switch into the pose");
    rig.cycle(st, false);  // clones the reference pose (evicting the oldest clone)
    rig.feed_imu(*st.filter, k);
    ExpectedEffect e;
    e.counters.predictions = 1;
    e.counters.switches = 1;
    e.slots = estimation::kMaxSlots - 1;
    e.states = estimation::kStateCapacity - estimation::kSlotSize;
    add("reference_switch_pose",
        "cycle at 99 states with a full-rotation switch into the current body pose (into its "
        "clone, taken the cycle before, at the top of the slots: moved to the peak)",
        std::move(st), StepInputs{}, e);
  }
  // The filter's worst cycles: a switch with a trigger and two delta poses
  // (the augmentation of a new PRF sighted then waits for the next cycle),
  // and that next cycle (the augmentation with a PRF drop, a trigger and two
  // delta poses). The report's worst cycle is the larger of the two.
  const auto worst_inputs = [&](State& st, std::uint64_t newest) {
    const auto& f = *st.filter;
    StepInputs in;
    const std::int64_t t_last = f.time_ns() + kImuPeriodNs;
    in.imu.push_back(rig.imu_sample(t_last));
    estimation::TriggerEvent tr;
    tr.line = Rig::kLine;
    tr.seq = st.next_seq++;
    tr.t_ns = t_last - std::int64_t(k / 2) * kImuPeriodNs - 600'000;
    in.trigger = tr;
    const std::uint64_t c1 = Rig::clone_seq(f, 1), c2 = Rig::clone_seq(f, 2);
    in.delta_poses.push_back(rig.delta_pose(f, c1, newest, {c1, newest}));
    in.delta_poses.push_back(rig.delta_pose(f, c2, newest, {c2, c1, newest}));
    return in;
  };
  ExpectedEffect worst;  // what both worst cycles do: the trigger's clone, the eviction, the updates
  worst.counters.predictions = 1;
  worst.counters.clones_taken = 1;
  worst.counters.clones_evicted = 1;
  worst.counters.clones_marginalized = 1;
  worst.counters.delta_pose_updates = 2;
  {
    State st = prfs_at_peak.copy();
    const std::uint64_t newest = Rig::newest_clone_seq(st);
    Rig::require(st.filter->add_prf(rig.prf_observation(*st.filter, 3, newest)), "PRF sighting");
    Rig::require(st.filter->request_switch_to_current_pose(estimation::SwitchRotation::kFull),
                 "switch into the pose");
    rig.cycle(st, false);  // clones the reference pose, queues the augmentation
    rig.feed_imu(*st.filter, k - 1);
    StepInputs in = worst_inputs(st, newest);
    ExpectedEffect e = worst;
    e.counters.switches = 1;
    e.slots = estimation::kMaxSlots - 1;
    e.states = estimation::kStateCapacity - estimation::kSlotSize;
    add("worst_cycle",
        "one cycle at 99 states: strapdown step + trigger (clone, eviction) + prediction + "
        "full-rotation switch into the current pose (its clone, taken the cycle before) + two 6-D "
        "delta-pose updates; a PRF augmentation due waits for the next cycle",
        std::move(st), std::move(in), e);
  }
  {
    State st = prfs_at_peak.copy();
    const std::uint64_t newest = Rig::newest_clone_seq(st);
    rig.feed_imu(*st.filter, k - 1);
    StepInputs in = worst_inputs(st, newest);
    in.switch_to_prf = 1;
    ExpectedEffect e = worst;
    e.counters.switches = 1;
    e.slots = estimation::kMaxSlots;
    e.states = estimation::kStateCapacity;
    add("worst_cycle_prf_switch",
        "one cycle at 99 states: strapdown step + trigger (clone, eviction) + prediction + "
        "full-rotation switch into a PRF (kept as the frame's landmark) + two 6-D delta-pose updates",
        std::move(st), std::move(in), e);
  }
  {
    State st = prfs_at_peak.copy();
    const std::uint64_t newest = Rig::newest_clone_seq(st);
    Rig::require(st.filter->add_prf(rig.prf_observation(*st.filter, 3, newest)), "PRF sighting");
    rig.cycle(st, false);  // queues the augmentation
    rig.feed_imu(*st.filter, k - 1);
    StepInputs in = worst_inputs(st, newest);
    ExpectedEffect e = worst;
    e.counters.prfs_augmented = 1;
    e.counters.prfs_dropped = 1;
    add("worst_cycle_augmentation",
        "one cycle at 99 states: strapdown step + trigger (clone, eviction) + PRF augmentation "
        "(drop at the peak) + prediction + two 6-D delta-pose updates",
        std::move(st), std::move(in), e);
  }
  return steps;
}

}  // namespace navbox::wcet
