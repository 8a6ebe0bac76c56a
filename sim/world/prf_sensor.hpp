// Simulated landmark (PRF) detector of Paper 4 §4.1: "With the quadrotor
// closer than two meters a noisy PRF measurement expressed in the virtual
// camera frame is simulated."
//
// At every trigger_divider-th trigger of its camera line, for every landmark
// whose origin is within max_range_m of the camera's optical centre (and, if
// max_off_axis_rad < π, within that angle of the optical axis; off by default:
// distance only), it produces the landmark pose in the camera frame C,
//   p_cam_prf = C_nav_camᵀ (p_nav_prf - p_nav_cam),  q_cam_prf = q_nav_cam⁻¹ q_nav_prf,
// with noise p̃ = p + n_p, C̃ = Exp(n_att) C in C (pose_noise.hpp; σ from
// Paper 4 Table 1: 2e-2 m, 0.1°), released delay_ns after the trigger.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <span>

#include "sim/world/camera_geometry.hpp"
#include "sim/world/landmark.hpp"
#include "sim/world/release_queue.hpp"
#include "sim/world/truth_state.hpp"
#include "sim/world/unit_normal.hpp"
#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

struct PrfSensorOptions {
  double max_range_m = 2.0;
  double max_off_axis_rad = std::numbers::pi;  ///< π: no field-of-view check
  double sigma_pos_m = 2e-2;
  double sigma_att_rad = 0.1 * std::numbers::pi / 180.0;
  bool add_noise = true;
  std::uint32_t trigger_divider = 1;  ///< observe on every n-th trigger (seq % n == 0)
  std::int64_t delay_ns = 0;
  estimation::CameraExtrinsics extrinsics = default_camera_extrinsics();
};

class PrfSensor {
 public:
  static constexpr std::size_t kMaxLandmarks = 16;
  static constexpr std::size_t kQueueCapacity = 256;

  PrfSensor(const PrfSensorOptions& options, std::span<const Landmark> landmarks,
            std::uint64_t seed);

  /// Every trigger of the camera line; returns the number of observations queued.
  int on_trigger(const estimation::TriggerEvent& trigger, const TruthState& body_at_trigger);

  /// Oldest observation released by t_ns, if any.
  std::optional<estimation::PrfObservation> poll(std::int64_t t_ns) {
    return queue_.pop_ready(t_ns);
  }

  /// True landmark poses (p_nav_prf_m, q_nav_prf).
  std::span<const Landmark> landmarks() const { return {landmarks_.data(), count_}; }
  std::size_t pending() const { return queue_.size(); }
  std::uint64_t dropped() const { return queue_.dropped(); }
  const PrfSensorOptions& options() const { return options_; }

 private:
  PrfSensorOptions options_;
  std::array<Landmark, kMaxLandmarks> landmarks_{};
  std::size_t count_ = 0;
  std::mt19937_64 rng_;
  UnitNormal normal_;
  ReleaseQueue<estimation::PrfObservation, kQueueCapacity> queue_;
};

}  // namespace navbox::sim
