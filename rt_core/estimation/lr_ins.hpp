// The Local Reference Inertial Navigation System (Paper 3 §4.4, Paper 4 §3):
// an error-state filter in feedback form around the strapdown, whose
// covariance lives in a fixed-capacity backend (square-root UD in the product;
// the dense reference in tests). Every structural operation - propagation,
// cloning at camera triggers, marginalization, PRF augmentation, reference
// switching - is one generalized prediction; measurements are Bierman updates.
// Work per cycle is bounded: at most max_updates_per_cycle measurements, and
// a PRF augmentation never in the prediction of a reference switch (it waits
// one cycle).
//
// Use: initialize(); then feed add_imu / add_trigger / add_delta_pose /
// add_prf / add_baro in time order and call cycle() at the filter rate. Inputs
// are validated when they arrive; a refused input is counted and changes
// nothing. No method allocates after construction. The object is large
// (hundreds of kB): construct it once, on the heap, before the RT phase.
//
// Precision: S is the scalar of the error-state filter (covariance, Jacobians,
// transition and noise accumulation). The direct state, the slot poses and the
// residuals are always double: they integrate 1 kHz increments over hours and
// subtract nearly equal poses, where float rounding alone would exceed the
// filter's own uncertainty (a float quaternion drifts ~1e-7 rad per step).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "hal/common/fixed_ring.hpp"
#include "rt_core/estimation/error_model.hpp"
#include "rt_core/estimation/inputs.hpp"
#include "rt_core/estimation/measurement_models.hpp"
#include "rt_core/estimation/prediction_interval.hpp"
#include "rt_core/estimation/reference_switch.hpp"
#include "rt_core/estimation/rejection.hpp"
#include "rt_core/estimation/state_layout.hpp"
#include "rt_core/estimation/strapdown.hpp"
#include "rt_core/math/ud_covariance.hpp"
#include "rt_core/math/vector_update.hpp"

namespace navbox::estimation {

inline constexpr int kMaxOdometrySensors = 4;

struct OdometrySensorOptions {
  std::uint32_t line = 0;    ///< trigger line of its images
  double max_delay_s = 0.5;  ///< clones older than this that it did not name are released
};

struct LrInsOptions {
  ImuNoiseDensities imu;
  /// Samples beyond these are refused (Rejection::kImuOutOfRange). The
  /// defaults lie beyond the rated range of every supported IMU (ADIS16470:
  /// ±2000 °/s = 34.9 rad/s, ±40 g = 392 m/s²), so only a corrupted sample,
  /// one the driver's own range check let through, reaches them.
  double imu_max_rate_radps = 100.0;
  double imu_max_specific_force_mps2 = 1000.0;
  CameraExtrinsics camera;
  std::array<OdometrySensorOptions, kMaxOdometrySensors> odometry{};
  int odometry_sensors = 1;
  bool prf_enabled = false;
  std::uint32_t prf_line = 0;
  double prf_max_delay_s = 0.5;
  /// Chi-square gates (99.9 % by default) for 6-, 2- and 1-dimensional measurements.
  double gate_chi2_6 = 22.46;
  double gate_chi2_2 = 13.82;
  double gate_chi2_1 = 10.83;
  int max_updates_per_cycle = 4;
  bool gravity_enabled = false;
  int gravity_every_cycles = 10;
  double gravity_sigma_mps2 = 0.05;  ///< base std. dev. of the gravity pseudo-measurement
  /// Skip the pseudo-measurement above this non-gravity specific force: it is
  /// only valid while the acceleration is dominated by gravity (Paper 3 §4.4).
  double gravity_max_accel_mps2 = 1.0;
  double gravity_mps2 = 9.81;
  /// First-estimate Jacobians (FEJ, Li & Mourikis): the main state's transition
  /// is linearized at its propagated (prior) position and velocity, and the
  /// slots' attitude Jacobians at the positions they were created with, so a
  /// rotation of the whole state about gravity stays unobservable, as it is.
  /// Off: every Jacobian at the current estimate (the plain EKF of the thesis),
  /// which gains spurious yaw information from its own corrections.
  bool first_estimate_jacobians = true;
};

struct InitialSigmas {
  double pos_m = 0.0;
  double height_m = -1.0;  ///< z alone (e.g. the error of a barometer's datum); < 0: pos_m
  double vel_mps = 0.01;
  double att_rad = 0.01;
  double accel_bias_mps2 = 0.01;
  double gyro_bias_radps = 0.001;
};

enum class SlotKind : std::uint8_t { kClone, kPrf };

/// Trigger line of the clone a switch into the current pose takes (no sensor's).
inline constexpr std::uint32_t kReferenceCloneLine = 0xFFFF'FFFFU;

template <typename S>
struct Slot {
  SlotKind kind = SlotKind::kClone;
  std::uint32_t line = 0;
  std::uint64_t seq = 0;
  std::int64_t t_ns = 0;
  std::uint32_t landmark = 0;  ///< for PRFs
  SlotPose<double> pose;
  /// Position the slot was created with (its first estimate): where its
  /// attitude Jacobians are linearized when first_estimate_jacobians is set.
  math::Vec3<double> p_first_nav_m = math::Vec3<double>::Zero();
};

/// A reference switch that happened, so that users (controller, simulation)
/// can re-express their own quantities: x' = R^T (x - p_ref).
struct SwitchEvent {
  std::int64_t t_ns = 0;
  std::uint32_t frame_id = 0;     ///< id of the new frame
  bool into_prf = false;
  std::uint32_t landmark = 0;
  SwitchRotation rotation = SwitchRotation::kYawOnly;
  Eigen::Vector3d p_ref_nav_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d r_apply = Eigen::Matrix3d::Identity();
};

struct LrInsCounters {
  std::uint64_t predictions = 0;
  std::uint64_t clones_taken = 0;
  std::uint64_t clones_marginalized = 0;
  std::uint64_t clones_evicted = 0;
  std::uint64_t prfs_augmented = 0;
  std::uint64_t prfs_dropped = 0;
  std::uint64_t switches = 0;
  std::uint64_t delta_pose_updates = 0;
  std::uint64_t prf_updates = 0;
  std::uint64_t reference_prf_updates = 0;  ///< observations of the reference landmark (absolute)
  std::uint64_t baro_updates = 0;
  std::uint64_t gravity_updates = 0;
  std::uint64_t imu_steps_without_covariance = 0;  ///< IMU record ring overflowed
};

template <typename S, typename Cov = math::UdCovariance<S, kFactorCapacity, kNoiseCapacity>>
class LrIns {
 public:
  using Scalar = S;
  using Covariance = Cov;
  using Vector = Eigen::Matrix<S, Cov::kCapacity, 1>;
  using Result = std::optional<Rejection>;  ///< empty: accepted
  // A UD factor needs kFactorCapacity for a switch into a PRF at full state to
  // keep its cheap structure (a smaller one triangularizes every row); the
  // dense reference of the tests needs only the state.
  static_assert(Cov::kCapacity >= kStateCapacity && Cov::kMaxNoise >= kNoiseCapacity);

  explicit LrIns(const LrInsOptions& options) : options_(options) {
    extrinsics_.p_body_cam_m = options.camera.p_body_cam;
    extrinsics_.c_body_cam = options.camera.q_body_cam.toRotationMatrix();
    gqg_ = continuous_noise<S>(options.imu);
  }

  bool initialize(const DirectState<double>& x0, std::int64_t t_ns, const InitialSigmas& sigma);

  Result add_imu(const ImuSample& sample);
  Result add_trigger(const TriggerEvent& trigger);
  Result add_delta_pose(const DeltaPose& m);
  Result add_prf(const PrfObservation& m);
  Result add_baro(const BaroSample& m);

  /// Requests a reference switch into the PRF of `landmark` at the next cycle.
  Result request_switch_to_prf(std::uint32_t landmark, SwitchRotation rotation);
  /// Requests a reference switch into the current body pose, as a switch
  /// into an augmented robot pose (Paper 4 §5): the next cycle clones the body
  /// pose at the end of its interval (line kReferenceCloneLine), the cycle
  /// after it switches into that clone and marginalizes it. The reference is
  /// exactly the body pose at the first cycle's end; the switch itself stays
  /// a switch into a state held unchanged, whose triangularization is cheap.
  Result request_switch_to_current_pose(SwitchRotation rotation);

  /// One filter cycle: the generalized prediction over the IMU steps since the
  /// last cycle (with clones, marginalizations, augmentation and switch inside),
  /// then at most max_updates_per_cycle queued measurements.
  void cycle();

  // Read-out.
  [[nodiscard]] const DirectState<double>& state() const { return x_; }
  /// Main position and velocity before the corrections since the last
  /// prediction (the prior): the next transition's linearization point with FEJ.
  [[nodiscard]] math::Vec3<double> prior_p_nav_m() const { return x_.p_nav_body_m - dp_since_prediction_m_; }
  [[nodiscard]] math::Vec3<double> prior_v_nav_mps() const { return x_.v_nav_body_mps - dv_since_prediction_mps_; }
  [[nodiscard]] const Cov& covariance() const { return cov_; }
  [[nodiscard]] int slot_count() const { return slot_count_; }
  [[nodiscard]] const Slot<double>& slot(int i) const { return slots_[std::size_t(i)]; }
  [[nodiscard]] int clone_count() const;
  [[nodiscard]] const RejectionCounters& rejections() const { return rejections_; }
  [[nodiscard]] const LrInsCounters& counters() const { return counters_; }
  [[nodiscard]] std::uint32_t frame_id() const { return frame_id_; }
  /// The landmark the frame was switched into, while its slot is held.
  [[nodiscard]] std::optional<std::uint32_t> reference_landmark() const { return reference_landmark_; }
  [[nodiscard]] std::optional<int> prf_slot(std::uint32_t landmark) const;
  [[nodiscard]] std::optional<int> clone_slot(std::uint32_t line, std::uint64_t seq) const;
  /// Switch events since the last call (at most one per cycle).
  [[nodiscard]] std::optional<SwitchEvent> take_switch_event() {
    auto e = switch_event_;
    switch_event_.reset();
    return e;
  }
  [[nodiscard]] const math::Vec3<double>& gravity_nav() const { return g_nav_; }
  [[nodiscard]] std::int64_t time_ns() const { return t_imu_ns_; }
  [[nodiscard]] std::size_t queued_measurements() const { return queue_.size(); }
  /// A generalized prediction failed (Rejection::kNumericalFailure): the
  /// direct state moved on over that interval while the covariance did not, so
  /// the filter no longer describes its own uncertainty. Held until the next
  /// initialize(); the fusion monitor reads it as the filter's health flag.
  [[nodiscard]] bool prediction_failed() const { return prediction_failed_; }

 private:
  struct ImuStep {
    std::int64_t t0_ns;
    std::int64_t t1_ns;
    DirectState<double> x0;
    StrapdownIncrement<double> inc;
  };
  struct LineState {
    bool seen = false;
    std::uint32_t line = 0;
    std::uint64_t last_seq = 0;
    std::int64_t last_t_ns = 0;
  };
  struct HolderState {  ///< what one measurement source still needs of the clones
    std::int64_t last_end_ns = -1;
    std::array<std::uint64_t, DeltaPose::kMaxKeyframes> keyframes{};
    int keyframe_count = 0;
  };
  struct PendingSwitch {
    bool into_prf = false;
    std::uint32_t landmark = 0;
    SwitchRotation rotation = SwitchRotation::kYawOnly;
    bool reference_cloned = false;  ///< into the pose: its clone (the last taken) is in a slot
    [[nodiscard]] bool ready() const { return into_prf || reference_cloned; }
    [[nodiscard]] bool wants_pose_clone() const { return !into_prf && !reference_cloned; }
  };
  struct PendingAugmentation {
    PrfObservation observation;
    int clone_slot = 0;
    bool waited = false;  ///< for a switch: it goes before the next one
  };
  enum class Outcome { kApplied, kRejected, kWait };
  using Measurement = std::variant<DeltaPose, PrfObservation, BaroSample>;

  Result reject(Rejection r) {
    rejections_.add(r);
    return r;
  }
  LineState* line_state(std::uint32_t line, bool create);
  bool holds(const HolderState& h, double max_delay_s, const Slot<double>& s) const;
  bool retained(const Slot<double>& s) const;
  std::optional<Rejection> classify_missing_trigger(std::uint32_t line, std::uint64_t seq) const;
  bool trigger_pending(std::uint32_t line, std::uint64_t seq) const;
  Result enqueue(const Measurement& m);

  /// What a cycle decided and took before its prediction is written.
  struct CyclePlan {
    std::array<bool, kMaxSlots> keep{};  ///< slots that survive the prediction
    int accepted_triggers = 0;           ///< due triggers that get a clone
    bool pose_clone = false;             ///< also the clone a switch into the pose goes into
    bool augmenting = false;             ///< a PRF is augmented
    bool switching = false;              ///< a reference switch is composed in
    int taps = 0;                        ///< clones taken in the interval
    std::array<SlotPose<double>, kMaxClonesPerCycle> tap_pose{};
    std::array<TriggerEvent, kMaxClonesPerCycle> tap_trigger{};
    /// The slots the prediction computes (taps, augmented PRF).
    [[nodiscard]] int lead_slots() const { return taps + (augmenting ? 1 : 0); }
    /// The rows it computes: main state and lead slots; the others are copies.
    [[nodiscard]] int computed_rows() const { return kMainSize + kSlotSize * lead_slots(); }
  };
  /// Where the slots go in a switched prediction (lr_ins_switch.hpp).
  struct SwitchLayout {
    std::optional<SwitchTransform<double>> transform;  ///< set when the switch is composed
    std::array<int, kMaxSlots> order{};                ///< new slot k is next[order[k]]
    int kept = 0;                                      ///< slots after the switch
    int reference_out = -1;                            ///< the PRF target's new slot
  };

  // The cycle (lr_ins_prediction.hpp; run_updates in lr_ins_updates.hpp).
  void plan_cycle(CyclePlan& plan);
  typename Cov::Prediction& reset_prediction(const CyclePlan& plan);
  bool write_interval_rows(typename Cov::Prediction& pr, const CyclePlan& plan,
                           std::int64_t t_start_ns);
  Slot<double> write_augmentation_rows(typename Cov::Prediction& pr, int taps);
  void write_survivor_copies(typename Cov::Prediction& pr, const CyclePlan& plan);
  int order_next_slots(const CyclePlan& plan, const Slot<double>& prf,
                       std::array<Slot<double>, kMaxSlots>& next) const;
  void adopt_predicted_slots(const CyclePlan& plan, const std::array<Slot<double>, kMaxSlots>& next,
                             int count, const SwitchLayout& layout);
  void run_updates();

  // Prediction (lr_ins_prediction.hpp).
  void plan_slots(int triggers_due, bool augmenting, bool& pose_clone, std::array<bool, kMaxSlots>& keep,
                  int& accepted_triggers);
  [[nodiscard]] bool is_switch_target(const Slot<double>& s) const;
  int replay_imu_steps(int accepted_triggers, bool pose_clone,
                       std::array<SlotPose<double>, kMaxClonesPerCycle>& poses,
                       std::array<TriggerEvent, kMaxClonesPerCycle>& triggers);

  // Reference switch (lr_ins_switch.hpp).
  void build_switch_rows(const SwitchTransform<double>& t, const std::array<Slot<double>, kMaxSlots>& next,
                         const std::array<int, kMaxSlots>& order, int count, int switch_slot);
  void add_staged_row(int final_row, S coefficient, int staged_row);
  void apply_switch_to_direct_states(const SwitchTransform<double>& t);
  void compose_switch(const std::array<Slot<double>, kMaxSlots>& next, int count, int lead,
                      SwitchLayout& layout);
  void finish_switch(const SwitchTransform<double>& transform, int reference_out);

  // Updates (lr_ins_updates.hpp).
  Outcome process(const Measurement& m);
  Outcome process_delta_pose(const DeltaPose& m);
  Outcome process_prf(const PrfObservation& m);
  Outcome process_baro(const BaroSample& m);
  void gravity_update();
  void fail_prediction();
  math::UpdateResult update(int rows, const Vec6<S>& residual, const Mat6<S>& r, double gate);
  void apply_correction();
  [[nodiscard]] math::Vec3<double> linearization_baseline(const Slot<double>& a, const Slot<double>& b) const;
  void linearize_at_prior(typename Cov::Prediction& pr, int taps,
                          const std::array<TriggerEvent, kMaxClonesPerCycle>& tap_trigger,
                          std::int64_t t_start_ns);
  void clear_h(int rows);

  LrInsOptions options_;
  Extrinsics<double> extrinsics_;
  MainMatrix<S> gqg_;
  bool initialized_ = false;
  bool prediction_failed_ = false;

  DirectState<double> x_;
  math::Vec3<double> g_nav_ = math::Vec3<double>(S(0), S(0), S(-9.81));
  std::int64_t t_imu_ns_ = 0;
  std::int64_t t_predicted_ns_ = 0;  ///< end of the last prediction interval

  Cov cov_;
  std::array<Slot<double>, kMaxSlots> slots_{};
  int slot_count_ = 0;

  FixedRing<ImuStep, 1024> imu_steps_;
  FixedRing<TriggerEvent, 8> triggers_;
  FixedRing<Measurement, 32> queue_;
  std::array<LineState, 4> lines_{};
  std::array<HolderState, kMaxOdometrySensors> odometry_holders_{};
  HolderState prf_holder_;
  std::optional<PendingAugmentation> augmentation_;
  std::optional<PendingSwitch> switch_;
  std::uint64_t reference_clones_ = 0;  ///< seq of the last pose reference clone
  std::optional<std::uint32_t> reference_landmark_;  ///< the frame's landmark, its slot held
  std::optional<SwitchEvent> switch_event_;
  std::uint32_t frame_id_ = 0;
  int cycles_since_gravity_ = 0;
  math::Vec3<double> f_nav_sum_ = math::Vec3<double>::Zero();
  double f_time_sum_s_ = 0.0;
  /// Corrections of the main position and velocity since the last prediction:
  /// posterior minus prior at the start of the next interval (FEJ).
  math::Vec3<double> dp_since_prediction_m_ = math::Vec3<double>::Zero();
  math::Vec3<double> dv_since_prediction_mps_ = math::Vec3<double>::Zero();

  RejectionCounters rejections_;
  LrInsCounters counters_;

  // Scratch.
  PredictionInterval<S> interval_;
  typename PredictionInterval<S>::Joint joint_noise_, joint_u_;
  Eigen::Matrix<S, PredictionInterval<S>::kMaxJoint, 1> joint_d_;
  typename Cov::Prediction staged_;  ///< prediction before a reference switch is composed
  math::MeasurementRows<S, Cov::kCapacity> h_;
  Vector delta_;
};

}  // namespace navbox::estimation

#include "rt_core/estimation/lr_ins_inputs.hpp"
#include "rt_core/estimation/lr_ins_prediction.hpp"
#include "rt_core/estimation/lr_ins_switch.hpp"
#include "rt_core/estimation/lr_ins_updates.hpp"

namespace navbox::estimation {
// The two product filters are compiled once, in lr_ins_double.cpp and
// lr_ins_float.cpp (library navbox_lr_ins, linked through navbox_rt_core): a
// translation unit that uses them does not instantiate their member functions
// again. The dense reference of the tests is compiled once the same way
// (sim/scenarios/dense_lr_ins.hpp).
extern template class LrIns<double>;
extern template class LrIns<float>;
}  // namespace navbox::estimation
