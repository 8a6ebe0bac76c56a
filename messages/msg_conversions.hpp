// Conversions between the DDS message types (navbox_msgs, generated from
// msg/*.idl) and navbox's own structs. Quaternions travel as (w, x, y, z),
// 6x6 covariances row-major. from_msg() copies without checking: the link
// validates incoming samples first (sample_validation.hpp).
#pragma once

#include "DeltaPose.h"
#include "Health.h"
#include "PrfObservation.h"
#include "SimCameraPose.h"
#include "StateEstimate.h"
#include "TriggerEvent.h"
#include "rt_core/estimation/inputs.hpp"
#include "messages/link_rejection.hpp"
#include "messages/out_samples.hpp"

namespace navbox::link {

using DeltaPoseMsg = navbox_msg_dds__DeltaPose_;
using PrfObservationMsg = navbox_msg_dds__PrfObservation_;
using TriggerEventMsg = navbox_msg_dds__TriggerEvent_;
using StateEstimateMsg = navbox_msg_dds__StateEstimate_;
using SimCameraPoseMsg = navbox_msg_dds__SimCameraPose_;
using HealthMsg = navbox_msg_dds__Health_;

DeltaPoseMsg to_msg(const estimation::DeltaPose& d);
estimation::DeltaPose from_msg(const DeltaPoseMsg& m);

PrfObservationMsg to_msg(const estimation::PrfObservation& o);
estimation::PrfObservation from_msg(const PrfObservationMsg& m);

TriggerEventMsg to_msg(const estimation::TriggerEvent& t);
estimation::TriggerEvent from_msg(const TriggerEventMsg& m);

StateEstimateMsg to_msg(const StateEstimate& s);
StateEstimate from_msg(const StateEstimateMsg& m);

SimCameraPoseMsg to_msg(const SimCameraPose& c);
SimCameraPose from_msg(const SimCameraPoseMsg& m);

/// link_rejections: the link's own counters, appended to the RT health.
HealthMsg to_msg(const Health& h, const LinkRejectionCounters& link_rejections);
Health from_msg(const HealthMsg& m, LinkRejectionCounters* link_rejections = nullptr);

}  // namespace navbox::link
