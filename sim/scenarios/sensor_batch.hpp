// The measurements the simulated sensors released in one tick, held in fixed
// storage so that they can be fed to the filter inside an allocation-counting
// scope.
#pragma once

#include <array>

#include "rt_core/estimation/inputs.hpp"

namespace navbox::sim {

struct SensorBatch {
  static constexpr std::size_t kCapacity = 8;
  std::array<estimation::DeltaPose, kCapacity> delta_poses{};
  std::array<estimation::PrfObservation, kCapacity> prfs{};
  std::array<estimation::BaroSample, kCapacity> baros{};
  std::size_t n_delta = 0, n_prf = 0, n_baro = 0;

  void clear() { n_delta = n_prf = n_baro = 0; }
  void add(const estimation::DeltaPose& m) { if (n_delta < kCapacity) delta_poses[n_delta++] = m; }
  void add(const estimation::PrfObservation& m) { if (n_prf < kCapacity) prfs[n_prf++] = m; }
  void add(const estimation::BaroSample& m) { if (n_baro < kCapacity) baros[n_baro++] = m; }

  template <typename Filter>
  void feed(Filter& f) const {
    for (std::size_t i = 0; i < n_delta; ++i) f.add_delta_pose(delta_poses[i]);
    for (std::size_t i = 0; i < n_prf; ++i) f.add_prf(prfs[i]);
    for (std::size_t i = 0; i < n_baro; ++i) f.add_baro(baros[i]);
  }
};

}  // namespace navbox::sim
