// The LR-INS tests' world: a truth trajectory integrated with the filter's own
// strapdown (so a noise-free filter tracks it exactly), trigger schedules,
// exact or noisy measurements computed from the known poses, feeding, a delay
// line for late measurements and a keyframe odometry. Test code: allocates
// freely.
#pragma once

#include "tests/unit/estimation/filter_basics.hpp"

namespace navbox::estimation::test {

// ---------------------------------------------------------------------------
// Truth trajectory.

/// Body motion: angular rate in B and acceleration in N as functions of time.
struct Motion {
  Vec3 rate_amp = Vec3::Zero();   ///< rad/s
  Vec3 accel_amp = Vec3::Zero();  ///< m/s^2
  static Motion still() { return {}; }
  /// Slow hover: a few deg/s, a few dm/s^2.
  static Motion hover() { return {Vec3(0.05, 0.04, 0.10), Vec3(0.3, 0.2, 0.1)}; }
  [[nodiscard]] Vec3 omega(double t) const {
    return rate_amp.cwiseProduct(
        Vec3(std::sin(1.1 * t), std::sin(0.7 * t + 1.0), std::cos(0.5 * t)));
  }
  [[nodiscard]] Vec3 accel_nav(double t) const {
    // Velocity amp / w sin(w t), position bounded.
    return accel_amp.cwiseProduct(Vec3(std::cos(0.9 * t), std::cos(0.6 * t), std::cos(1.3 * t)));
  }
};

/// Integrates the true body state with the filter's own strapdown (double), so
/// that a filter fed the true IMU data reproduces it exactly; poses at any time
/// use the same partial step as the filter's clones.
class Truth {
 public:
  Truth(const DirectState<double>& x0, std::int64_t t0_ns, double g = kGravity)
      : x_(x0), t_ns_(t0_ns), g_(0.0, 0.0, -g) {}

  /// Advances to t_ns with the true (bias- and noise-free) rate and specific force.
  void advance(std::int64_t t_ns, const Vec3& omega, const Vec3& f) {
    Step s{t_ns_, t_ns, x_, StrapdownIncrement<double>{omega, f}};
    strapdown_step<double>(x_, s.inc, g_, seconds(t_ns - t_ns_));
    steps_.push_back(s);
    t_ns_ = t_ns;
  }

  [[nodiscard]] SlotPose<double> pose_at(std::int64_t t_ns) const {
    if (t_ns == t_ns_ || steps_.empty()) return {x_.p_nav_body_m, x_.q_nav_body};
    const auto it = std::lower_bound(steps_.begin(), steps_.end(), t_ns,
                                     [](const Step& s, std::int64_t t) { return s.t1 < t; });
    EXPECT_TRUE(it != steps_.end() && it->t0 < t_ns) << "pose_at outside the recorded span";
    DirectState<double> x = it->x0;
    strapdown_step<double>(x, it->inc, g_, seconds(t_ns - it->t0));
    return {x.p_nav_body_m, x.q_nav_body};
  }

  [[nodiscard]] const DirectState<double>& state() const { return x_; }
  [[nodiscard]] std::int64_t time_ns() const { return t_ns_; }
  [[nodiscard]] const Vec3& g() const { return g_; }

 private:
  struct Step {
    std::int64_t t0, t1;
    DirectState<double> x0;
    StrapdownIncrement<double> inc;
  };
  DirectState<double> x_;
  std::int64_t t_ns_;
  Vec3 g_;
  std::vector<Step> steps_;
};

/// Pose of a camera rigidly mounted on a body pose.
inline SlotPose<double> camera_pose(const SlotPose<double>& body, const CameraExtrinsics& c) {
  return {body.p_nav_m + body.q_nav * c.p_body_cam, (body.q_nav * c.q_body_cam).normalized()};
}

/// Delta pose of eq. 47, independent of measurement_models.hpp: pose of C2 in C1.
inline std::pair<Vec3, Quat> true_delta_pose(const SlotPose<double>& b1, const SlotPose<double>& b2,
                                             const CameraExtrinsics& c) {
  const SlotPose<double> c1 = camera_pose(b1, c), c2 = camera_pose(b2, c);
  return {c1.q_nav.conjugate() * (c2.p_nav_m - c1.p_nav_m),
          (c1.q_nav.conjugate() * c2.q_nav).normalized()};
}

/// Landmark pose in the camera frame (Paper 4 eq. 18), independent of the models.
inline std::pair<Vec3, Quat> true_prf_observation(const SlotPose<double>& body,
                                                  const SlotPose<double>& landmark,
                                                  const CameraExtrinsics& c) {
  const SlotPose<double> cam = camera_pose(body, c);
  return {cam.q_nav.conjugate() * (landmark.p_nav_m - cam.p_nav_m),
          (cam.q_nav.conjugate() * landmark.q_nav).normalized()};
}

/// A 6x6 SPD covariance with position sigma sp, rotation sigma sr and mild correlations.
inline Mat6d pose_covariance(double sp, double sr, double correlation = 0.2) {
  Mat6d l = Mat6d::Zero();
  for (int i = 0; i < 6; ++i) {
    l(i, i) = i < 3 ? sp : sr;
    for (int j = 0; j < i; ++j) l(i, j) = correlation * 0.5 * (l(i, i) + (j < 3 ? sp : sr)) / 3.0;
  }
  Mat6d r = l * l.transpose();
  return 0.5 * (r + r.transpose());
}

/// Draws n ~ N(0, r).
inline Vec6d draw(Rng& rng, const Mat6d& r) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vec6d z;
  for (int i = 0; i < 6; ++i) z(i) = normal(rng);
  return Eigen::LLT<Mat6d>(r).matrixL() * z;
}
inline Vec3 draw3(Rng& rng, double sigma) {
  std::normal_distribution<double> normal(0.0, sigma);
  return Vec3(normal(rng), normal(rng), normal(rng));
}

/// Uniform in [-1, 1]^3.
inline Vec3 rand3(Rng& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(rng), u(rng), u(rng));
}

struct TriggerLine {
  std::uint32_t line = kLine0;
  std::int64_t period_ns = 100 * kMs;
  std::int64_t offset_ns = 3'300'000;
};

struct SimConfig {
  std::int64_t t0_ns = 1'000 * kMs;
  std::int64_t imu_period_ns = 5 * kMs;  // 200 Hz
  Motion motion = Motion::hover();
  DirectState<double> x0{};  ///< true initial state (its biases are ignored)
  Vec3 accel_bias = Vec3(0.02, -0.015, 0.01);
  Vec3 gyro_bias = Vec3(1.0e-3, -5.0e-4, 8.0e-4);
  bool imu_noise = false;  ///< white noise and bias random walk of `noise`
  ImuNoiseDensities noise = adis_noise();
  std::vector<TriggerLine> lines = {TriggerLine{}};
  CameraExtrinsics camera = test_camera();
  std::uint64_t seed = 42;
};

/// The simulated world: truth, IMU errors, trigger schedule, measurements.
class Sim {
 public:
  struct Tick {
    ImuSample imu;
    std::vector<TriggerEvent> triggers;  ///< triggers in (previous sample, this sample]
  };

  explicit Sim(const SimConfig& c)
      : c_(c), truth_(c.x0, c.t0_ns), ba_(c.accel_bias), bw_(c.gyro_bias), rng_(c.seed) {
    for (const auto& l : c.lines) next_seq_[l.line] = 1;
  }

  /// Advances by one IMU period; returns the measured sample and the triggers crossed.
  Tick tick() {
    const std::int64_t t0 = truth_.time_ns(), t1 = t0 + c_.imu_period_ns;
    const double t = seconds(t1 - c_.t0_ns);
    const Vec3 omega = c_.motion.omega(t);
    const Vec3 f = truth_.state().q_nav_body.conjugate() * (c_.motion.accel_nav(t) - truth_.g());
    Tick out;
    for (const auto& l : c_.lines) {
      // Trigger k (k = 1, 2, ...) at t0_ns + offset + (k - 1) period.
      for (;;) {
        const std::uint64_t k = next_seq_[l.line];
        const std::int64_t tk = c_.t0_ns + l.offset_ns + std::int64_t(k - 1) * l.period_ns;
        if (tk > t1) break;
        out.triggers.push_back(TriggerEvent{l.line, k, tk});
        trigger_t_[{l.line, k}] = tk;
        ++next_seq_[l.line];
      }
    }
    std::sort(out.triggers.begin(), out.triggers.end(),
              [](const TriggerEvent& a, const TriggerEvent& b) { return a.t_ns < b.t_ns; });
    truth_.advance(t1, omega, f);
    out.imu.t_ns = t1;
    out.imu.omega_body_radps = omega + bw_;
    out.imu.f_body_mps2 = f + ba_;
    if (c_.imu_noise) {
      const double dt = seconds(c_.imu_period_ns);
      out.imu.omega_body_radps += draw3(rng_, c_.noise.gyro_radps_per_rthz / std::sqrt(dt));
      out.imu.f_body_mps2 += draw3(rng_, c_.noise.accel_mps2_per_rthz / std::sqrt(dt));
      bw_ += draw3(rng_, c_.noise.gyro_bias_radps2_per_rthz * std::sqrt(dt));
      ba_ += draw3(rng_, c_.noise.accel_bias_mps3_per_rthz * std::sqrt(dt));
    }
    return out;
  }

  /// The initial estimate: truth minus `error` (dp, dv, dsigma, dba, dbw) in
  /// the filter's convention, true = estimate + error.
  [[nodiscard]] DirectState<double> estimate(const Eigen::Matrix<double, 15, 1>& error) const {
    DirectState<double> e;
    e.p_nav_body_m = c_.x0.p_nav_body_m - error.segment<3>(kPos);
    e.v_nav_body_mps = c_.x0.v_nav_body_mps - error.segment<3>(kVel);
    e.q_nav_body = (exp_q(-error.segment<3>(kAtt)) * c_.x0.q_nav_body).normalized();
    e.accel_bias_mps2 = c_.accel_bias - error.segment<3>(kAccBias);
    e.gyro_bias_radps = c_.gyro_bias - error.segment<3>(kGyroBias);
    return e;
  }
  /// Initial estimate with a small velocity and attitude error and zero biases.
  [[nodiscard]] DirectState<double> default_estimate() const {
    Eigen::Matrix<double, 15, 1> e = Eigen::Matrix<double, 15, 1>::Zero();
    e.segment<3>(kVel) = Vec3(0.02, -0.01, 0.015);
    e.segment<3>(kAtt) = Vec3(0.004, -0.003, 0.006);
    e.segment<3>(kAccBias) = c_.accel_bias;
    e.segment<3>(kGyroBias) = c_.gyro_bias;
    return estimate(e);
  }

  [[nodiscard]] std::int64_t trigger_time(std::uint32_t line, std::uint64_t seq) const {
    const auto it = trigger_t_.find({line, seq});
    EXPECT_TRUE(it != trigger_t_.end()) << "no trigger " << line << "/" << seq;
    return it == trigger_t_.end() ? 0 : it->second;
  }
  [[nodiscard]] SlotPose<double> pose_at_trigger(std::uint32_t line, std::uint64_t seq) const {
    return truth_.pose_at(trigger_time(line, seq));
  }

  /// Delta pose seq1 -> seq2 on `line` (exact unless `noisy`; noise drawn from cov).
  DeltaPose delta_pose(std::uint32_t sensor, std::uint32_t line, std::uint64_t seq1,
                       std::uint64_t seq2, const std::vector<std::uint64_t>& keyframes,
                       const Mat6d& cov, bool noisy) {
    auto [p, q] =
        true_delta_pose(pose_at_trigger(line, seq1), pose_at_trigger(line, seq2), c_.camera);
    DeltaPose m;
    m.sensor = sensor;
    m.line = line;
    m.seq_start = seq1;
    m.seq_end = seq2;
    m.covariance = cov;
    if (noisy) perturb(p, q, cov);
    m.p_c1_c2 = p;
    m.q_c1_c2 = q;
    m.keyframe_count = int(keyframes.size());
    for (std::size_t i = 0; i < keyframes.size(); ++i) m.keyframes[i] = keyframes[i];
    return m;
  }

  PrfObservation prf_observation(std::uint32_t landmark, const SlotPose<double>& landmark_pose,
                                 std::uint32_t line, std::uint64_t seq, const Mat6d& cov,
                                 bool noisy) {
    auto [p, q] = true_prf_observation(pose_at_trigger(line, seq), landmark_pose, c_.camera);
    PrfObservation m;
    m.landmark = landmark;
    m.line = line;
    m.seq = seq;
    m.covariance = cov;
    if (noisy) perturb(p, q, cov);
    m.p_cam_prf = p;
    m.q_cam_prf = q;
    return m;
  }

  /// Adds pose noise n ~ N(0, cov): position additive, rotation from the left.
  void perturb(Vec3& p, Quat& q, const Mat6d& cov) {
    const Vec6d n = draw(rng_, cov);
    p += n.head<3>();
    q = (exp_q(n.tail<3>()) * q).normalized();
  }

  BaroSample baro(double sigma, bool noisy) {
    BaroSample b;
    b.t_ns = truth_.time_ns();
    b.height_m = truth_.state().p_nav_body_m.z();
    b.sigma_m = sigma;
    if (noisy) b.height_m += std::normal_distribution<double>(0.0, sigma)(rng_);
    return b;
  }

  /// The sequence number the next trigger on `line` will get.
  [[nodiscard]] std::uint64_t next_seq(std::uint32_t line) const { return next_seq_.at(line); }
  [[nodiscard]] const Truth& truth() const { return truth_; }
  [[nodiscard]] std::int64_t time_ns() const { return truth_.time_ns(); }
  [[nodiscard]] const SimConfig& config() const { return c_; }
  [[nodiscard]] const Vec3& accel_bias() const { return ba_; }
  [[nodiscard]] const Vec3& gyro_bias() const { return bw_; }
  Rng& rng() { return rng_; }

 private:
  SimConfig c_;
  Truth truth_;
  Vec3 ba_, bw_;
  Rng rng_;
  std::map<std::uint32_t, std::uint64_t> next_seq_;
  std::map<std::pair<std::uint32_t, std::uint64_t>, std::int64_t> trigger_t_;
};

// ---------------------------------------------------------------------------
// Feeding.

using Input = std::variant<DeltaPose, PrfObservation, BaroSample>;

template <typename F>
std::optional<Rejection> feed(F& f, const Input& in) {
  if (const auto* d = std::get_if<DeltaPose>(&in)) return f.add_delta_pose(*d);
  if (const auto* p = std::get_if<PrfObservation>(&in)) return f.add_prf(*p);
  return f.add_baro(std::get<BaroSample>(in));
}

/// Triggers then the IMU sample of one tick; expects both accepted.
template <typename F>
void feed_tick(F& f, const Sim::Tick& tick) {
  for (const auto& tr : tick.triggers) {
    const auto r = f.add_trigger(tr);
    EXPECT_FALSE(r) << "trigger refused: " << rejection_name(*r);
  }
  const auto r = f.add_imu(tick.imu);
  EXPECT_FALSE(r) << "imu refused: " << rejection_name(*r);
}

/// Measurements delivered at a later time (processing delay of the companion).
class DelayLine {
 public:
  void push(std::int64_t t_deliver_ns, const Input& in) {
    items_.push_back({t_deliver_ns, order_++, in});
    std::stable_sort(items_.begin(), items_.end(), [](const Item& a, const Item& b) {
      return a.t != b.t ? a.t < b.t : a.order < b.order;
    });
  }
  /// Inputs due at t_ns, in delivery order.
  std::vector<Input> pop_due(std::int64_t t_ns) {
    std::vector<Input> out;
    while (!items_.empty() && items_.front().t <= t_ns) {
      out.push_back(items_.front().in);
      items_.erase(items_.begin());
    }
    return out;
  }
  [[nodiscard]] bool empty() const { return items_.empty(); }

 private:
  struct Item {
    std::int64_t t;
    std::uint64_t order;
    Input in;
  };
  std::vector<Item> items_;
  std::uint64_t order_ = 0;
};

/// Keyframe visual odometry on one trigger line: every image after the first
/// gets a delta pose from the current keyframe, delivered `delay` after its
/// trigger; every `keyframe_every`-th image becomes the new keyframe; the list
/// sent with each measurement names the last `keep` keyframes.
class KeyframeVo {
 public:
  KeyframeVo(std::uint32_t sensor, std::uint32_t line, std::int64_t delay_ns, int keyframe_every,
             int keep, const Mat6d& cov, bool noisy)
      : sensor_(sensor),
        line_(line),
        delay_ns_(delay_ns),
        every_(keyframe_every),
        keep_(keep),
        cov_(cov),
        noisy_(noisy) {}

  /// Call once per trigger (any line; others are ignored) after the tick that captured it.
  void on_trigger(Sim& sim, DelayLine& out, const TriggerEvent& tr) {
    if (tr.line != line_) return;
    if (keyframes_.empty()) {
      keyframes_.push_back(tr.seq);
      return;
    }
    const std::uint64_t kf = keyframes_.back();
    if (++since_keyframe_ >= every_) {
      since_keyframe_ = 0;
      keyframes_.push_back(tr.seq);
      if (int(keyframes_.size()) > keep_) keyframes_.erase(keyframes_.begin());
    }
    out.push(tr.t_ns + delay_ns_,
             sim.delta_pose(sensor_, line_, kf, tr.seq, keyframes_, cov_, noisy_));
    ++sent_;
  }

  [[nodiscard]] const std::vector<std::uint64_t>& keyframes() const { return keyframes_; }
  [[nodiscard]] int sent() const { return sent_; }
  [[nodiscard]] std::uint32_t line() const { return line_; }

 private:
  std::uint32_t sensor_, line_;
  std::int64_t delay_ns_;
  int every_, keep_;
  Mat6d cov_;
  bool noisy_;
  std::vector<std::uint64_t> keyframes_;
  int since_keyframe_ = 0;
  int sent_ = 0;
};

}  // namespace navbox::estimation::test
