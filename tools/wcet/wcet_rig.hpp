// Brings an LR-INS to full capacity (99 states: 15 main + 12 clones + 2 PRFs)
// through its public API only, in the two slot orders that make its steps
// most expensive, and makes the inputs of the measured steps. The UD factor
// re-triangularizes every row below the highest slot a prediction changes
// (the unchanged peak is kept), so the worst case of a step is the order in
// which the slot it removes sits at the peak of the triangle:
//   kClonesAtPeak  [PRF2, PRF1, c12 ... c1]   evicting or marginalizing c1
//                                            touches every row
//   kPrfsAtPeak    [c13 ... c2, PRF2, PRF1]   dropping PRF1 at an augmentation
//                                            touches every row
// Motion is synthetic (rates and specific forces varying on every axis, so
// every Jacobian block is dense); measurements are computed from the
// filter's own slot poses, so they pass the gate and every update is applied.
// Test code: allocates freely (outside the measured steps).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::wcet {

inline constexpr std::int64_t kImuPeriodNs = 1'000'000;  ///< 1 kHz IMU

enum class SlotOrder { kClonesAtPeak, kPrfsAtPeak };

/// The product filter's covariance backend (another one can be timed instead).
template <typename S>
using ProductCovariance =
    math::UdCovariance<S, estimation::kFactorCapacity, estimation::kNoiseCapacity>;

/// A filter and the next trigger sequence number of its camera line.
template <typename S, typename Cov = ProductCovariance<S>>
struct FilterState {
  std::unique_ptr<estimation::LrIns<S, Cov>> filter;
  std::uint64_t next_seq = 1;

  FilterState copy() const {
    return {std::make_unique<estimation::LrIns<S, Cov>>(*filter), next_seq};
  }
};

template <typename S, typename Cov = ProductCovariance<S>>
class WcetRig {
 public:
  using Filter = estimation::LrIns<S, Cov>;
  using State = FilterState<S, Cov>;
  static constexpr std::uint32_t kLine = 0;

  /// `imu_per_cycle`: IMU samples in one prediction interval (10: filter at 100 Hz).
  explicit WcetRig(int imu_per_cycle) : imu_per_cycle_(imu_per_cycle) {
    options_.imu = estimation::imu_noise_densities(sim::ImuNoise::adis16407());
    options_.camera.p_body_cam = Eigen::Vector3d(0.10, -0.03, 0.05);
    options_.camera.q_body_cam =
        Eigen::Quaterniond(Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitX()));
    options_.odometry[0].line = kLine;
    options_.odometry[0].max_delay_s = 1e6;  // clones are held until the bookkeeping releases them
    options_.prf_enabled = true;
    options_.prf_line = kLine;
    options_.prf_max_delay_s = 1e6;
  }

  [[nodiscard]] int imu_per_cycle() const { return imu_per_cycle_; }
  [[nodiscard]] const estimation::LrInsOptions& options() const { return options_; }

  /// The IMU sample at time t (rates and specific forces on every axis).
  [[nodiscard]] estimation::ImuSample imu_sample(std::int64_t t_ns) const {
    const double t = double(t_ns) * 1e-9, w = 2.0 * M_PI;
    estimation::ImuSample s;
    s.t_ns = t_ns;
    s.omega_body_radps = Eigen::Vector3d(0.4 * std::sin(w * 0.5 * t), 0.3 * std::cos(w * 0.3 * t),
                                         0.2 * std::sin(w * 0.2 * t) + 0.05);
    s.f_body_mps2 = Eigen::Vector3d(0.8 * std::sin(w * 0.4 * t), 0.6 * std::cos(w * 0.25 * t),
                                    9.81 + 0.3 * std::sin(w * 0.7 * t));
    return s;
  }

  /// n IMU samples after the filter's current time.
  void feed_imu(Filter& f, int n) const {
    for (int i = 0; i < n; ++i)
      require(f.add_imu(imu_sample(f.time_ns() + kImuPeriodNs)), "IMU sample");
  }

  /// A trigger inside the IMU step that ends `samples_back` samples before the
  /// filter's time (0.4 ms after that step's start): inside the interval of
  /// the next prediction as long as samples_back < the samples fed since it.
  [[nodiscard]] estimation::TriggerEvent trigger_inside(const State& s, int samples_back) const {
    estimation::TriggerEvent t;
    t.line = kLine;
    t.seq = s.next_seq;
    t.t_ns = s.filter->time_ns() - std::int64_t(samples_back) * kImuPeriodNs - 600'000;
    return t;
  }

  /// One filter cycle of imu_per_cycle samples, with a trigger inside it if asked.
  void cycle(State& s, bool with_trigger) const {
    feed_imu(*s.filter, imu_per_cycle_);
    if (with_trigger) {
      require(s.filter->add_trigger(trigger_inside(s, imu_per_cycle_ / 2)), "trigger");
      ++s.next_seq;
    }
    s.filter->cycle();
  }

  /// Full capacity in the given slot order, the covariance densified by PRF updates.
  [[nodiscard]] State full_capacity(SlotOrder order) const {
    State s{std::make_unique<Filter>(options_), 1};
    estimation::DirectState<double> x0;
    x0.v_nav_body_mps = Eigen::Vector3d(1.0, 0.2, 0.0);
    estimation::InitialSigmas sigma;
    sigma.pos_m = 1e-3;
    sigma.att_rad = 1e-3;
    sigma.accel_bias_mps2 = 1e-3;
    sigma.gyro_bias_radps = 1e-5;
    if (!s.filter->initialize(x0, 1'000'000'000, sigma))
      throw std::runtime_error("initialize refused");
    if (order == SlotOrder::kClonesAtPeak) {
      for (int c = 0; c < estimation::kMaxClones; ++c) cycle(s, true);
      augment(s, 1, newest_clone_seq(s));
      augment(s, 2, newest_clone_seq(s));
    } else {
      cycle(s, true);
      augment(s, 1, newest_clone_seq(s));
      augment(s, 2, newest_clone_seq(s));
      for (int c = 0; c < estimation::kMaxClones; ++c) cycle(s, true);  // the last one evicts c1
    }
    // PRF pose updates from several clones: they correlate every slot and
    // release nothing (the PRF holder is not the clones' odometry holder).
    for (int k = 0; k < 6; ++k) {
      const std::uint32_t landmark = 1 + std::uint32_t(k % 2);
      require(s.filter->add_prf(prf_observation(*s.filter, landmark, clone_seq(*s.filter, k))),
              "PRF update");
      cycle(s, false);
    }
    const auto& f = *s.filter;
    if (f.slot_count() != estimation::kMaxSlots ||
        f.covariance().size() != estimation::kStateCapacity ||
        f.clone_count() != estimation::kMaxClones || f.rejections().total() != 0 ||
        f.counters().prf_updates != 6) {
      throw std::runtime_error("full capacity not reached: " + std::to_string(f.slot_count()) +
                               " slots, " + std::to_string(f.covariance().size()) + " states, " +
                               std::to_string(f.rejections().total()) + " rejections");
    }
    return s;
  }

  /// Queues the first sighting of `landmark` from clone `seq` and runs the two
  /// cycles that process it (the second one augments the PRF).
  void augment(State& s, std::uint32_t landmark, std::uint64_t seq) const {
    require(s.filter->add_prf(prf_observation(*s.filter, landmark, seq)), "PRF sighting");
    cycle(s, false);
    cycle(s, false);
  }

  /// The filter's clone that is `k` clones older than the newest.
  [[nodiscard]] static std::uint64_t clone_seq(const Filter& f, int k) {
    int seen = 0;
    for (int i = 0; i < f.slot_count(); ++i) {
      if (f.slot(i).kind != estimation::SlotKind::kClone || f.slot(i).line != kLine) continue;
      if (seen++ == k) return f.slot(i).seq;
    }
    throw std::runtime_error("no clone " + std::to_string(k));
  }
  [[nodiscard]] static std::uint64_t newest_clone_seq(const State& s) {
    return clone_seq(*s.filter, 0);
  }
  [[nodiscard]] static std::uint64_t oldest_clone_seq(const Filter& f) {
    return clone_seq(f, f.clone_count() - 1);
  }

  /// Camera pose of a body pose.
  [[nodiscard]] estimation::SlotPose<double> camera(
      const estimation::SlotPose<double>& body) const {
    return {body.p_nav_m + body.q_nav * options_.camera.p_body_cam,
            (body.q_nav * options_.camera.q_body_cam).normalized()};
  }

  /// Observation of `landmark` from clone `seq`: a held PRF's pose as the
  /// filter knows it, or, for a new landmark, a pose 3 m in front of the camera.
  [[nodiscard]] estimation::PrfObservation prf_observation(const Filter& f, std::uint32_t landmark,
                                                           std::uint64_t seq) const {
    const auto cs = f.clone_slot(kLine, seq);
    if (!cs) throw std::runtime_error("no clone " + std::to_string(seq) + " for a PRF observation");
    const estimation::SlotPose<double> cam = camera(f.slot(*cs).pose);
    estimation::SlotPose<double> lm;
    if (const auto ps = f.prf_slot(landmark)) {
      lm = f.slot(*ps).pose;
    } else {
      lm.p_nav_m = cam.p_nav_m + cam.q_nav * Eigen::Vector3d(0.2 * landmark, -0.1, 3.0);
      lm.q_nav = (cam.q_nav * Eigen::Quaterniond(Eigen::AngleAxisd(
                                  0.3 * landmark, Eigen::Vector3d(1, 2, 3).normalized())))
                     .normalized();
    }
    estimation::PrfObservation o;
    o.landmark = landmark;
    o.line = kLine;
    o.seq = seq;
    o.p_cam_prf = cam.q_nav.conjugate() * (lm.p_nav_m - cam.p_nav_m);
    o.q_cam_prf = (cam.q_nav.conjugate() * lm.q_nav).normalized();
    o.covariance = pose_covariance(0.02, 0.01);
    return o;
  }

  /// Keyframe delta pose from clone seq1 to clone seq2 (eq. 44), from the filter's poses.
  [[nodiscard]] estimation::DeltaPose delta_pose(
      const Filter& f, std::uint64_t seq1, std::uint64_t seq2,
      const std::vector<std::uint64_t>& keyframes) const {
    const auto s1 = f.clone_slot(kLine, seq1), s2 = f.clone_slot(kLine, seq2);
    if (!s1 || !s2) throw std::runtime_error("no clone pair for a delta pose");
    const estimation::SlotPose<double> c1 = camera(f.slot(*s1).pose), c2 = camera(f.slot(*s2).pose);
    estimation::DeltaPose m;
    m.sensor = 0;
    m.line = kLine;
    m.seq_start = seq1;
    m.seq_end = seq2;
    m.p_c1_c2 =
        c1.q_nav.conjugate() * (c2.p_nav_m - c1.p_nav_m) + Eigen::Vector3d(0.002, -0.001, 0.0015);
    m.q_c1_c2 = (c1.q_nav.conjugate() * c2.q_nav).normalized();
    m.covariance = pose_covariance(0.01, 0.005);
    m.keyframe_count = int(keyframes.size());
    for (std::size_t i = 0; i < keyframes.size() && i < m.keyframes.size(); ++i)
      m.keyframes[i] = keyframes[i];
    return m;
  }

  /// A 6x6 SPD covariance with sigmas sp (position) and sr (rotation), mildly correlated.
  static Eigen::Matrix<double, 6, 6> pose_covariance(double sp, double sr) {
    Eigen::Matrix<double, 6, 6> l = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i = 0; i < 6; ++i) {
      l(i, i) = i < 3 ? sp : sr;
      for (int j = 0; j < i; ++j) l(i, j) = 0.1 * std::min(l(i, i), j < 3 ? sp : sr);
    }
    const Eigen::Matrix<double, 6, 6> r = l * l.transpose();
    return 0.5 * (r + r.transpose());
  }

  static void require(const std::optional<estimation::Rejection>& r, const char* what) {
    if (r)
      throw std::runtime_error(std::string(what) + " refused: " + estimation::rejection_name(*r));
  }

 private:
  int imu_per_cycle_;
  estimation::LrInsOptions options_;
};

}  // namespace navbox::wcet
