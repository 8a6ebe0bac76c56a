// The SPSC rings between navbox-rt's threads and its link thread. Owned by
// navbox-rt; DdsLink holds references. Out-rings: an RT thread produces, the
// link thread consumes and publishes. In-rings: the link thread produces
// validated samples, the filter thread consumes. Capacities are compile-time
// (fixed memory); each is a few hundred ms of traffic at the nominal rates.
#pragma once

#include "rt_core/estimation/inputs.hpp"
#include "rt_core/executive/spsc_ring.hpp"
#include "messages/out_samples.hpp"

namespace navbox::link {

using StateOutRing = executive::SpscRing<StateEstimate, 16>;
using TriggerOutRing = executive::SpscRing<estimation::TriggerEvent, 64>;
using HealthOutRing = executive::SpscRing<Health, 4>;
using SimCameraPoseOutRing = executive::SpscRing<SimCameraPose, 64>;
using DeltaPoseInRing = executive::SpscRing<estimation::DeltaPose, 32>;
using PrfInRing = executive::SpscRing<estimation::PrfObservation, 32>;

struct LinkRings {
  StateOutRing& state;
  TriggerOutRing& triggers;
  HealthOutRing& health;
  SimCameraPoseOutRing* sim_camera_poses;  ///< nullptr: not a simulation board
  DeltaPoseInRing& delta_poses;
  PrfInRing& prf_observations;
};

}  // namespace navbox::link
