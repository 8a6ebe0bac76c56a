// Error-state layout of the LR-INS (Paper 3 eq. 18, Paper 4 eq. 11):
//   [ 0, 15)  main state  dp, dv, dsigma (attitude error, navigation frame), dba, dbw
//   [15, 99)  slots of 6  clones (pose at a camera trigger) and potential
//                         reference frames (PRF pose), newest next to the main
//                         state, oldest at the peak of the UD triangle.
// Capacity: the thesis' worst case is keyframes (up to 5) + triggers in flight
// (4) + a second odometry sensor's clones (3) = 12 clone slots, + 2 PRF slots:
// 14 slots, 15 + 14 * 6 = 99 states.
#pragma once

namespace navbox::estimation {

inline constexpr int kMainSize = 15;
inline constexpr int kPos = 0;
inline constexpr int kVel = 3;
inline constexpr int kAtt = 6;
inline constexpr int kAccBias = 9;
inline constexpr int kGyroBias = 12;

inline constexpr int kSlotSize = 6;  ///< position error, attitude error
inline constexpr int kSlotPos = 0;
inline constexpr int kSlotAtt = 3;

inline constexpr int kMaxClones = 12;
inline constexpr int kMaxPrfs = 2;
inline constexpr int kMaxSlots = kMaxClones + kMaxPrfs;
inline constexpr int kStateCapacity = kMainSize + kSlotSize * kMaxSlots;  // 99
/// The UD factor's storage: one slot more than the state, for the old pose of
/// a PRF a switch goes into. The switch keeps the landmark as a slot of the
/// new frame (its rows a function of that old pose, which sits at the peak of
/// the triangle until the prediction marginalizes it), so at full capacity
/// the prediction briefly holds kStateCapacity + kSlotSize states.
inline constexpr int kFactorCapacity = kStateCapacity + kSlotSize;  // 105

/// Clones that can be taken inside one prediction (triggers between two cycles).
inline constexpr int kMaxClonesPerCycle = 3;
/// PRF augmentations executed inside one prediction.
inline constexpr int kMaxAugmentationsPerCycle = 1;
/// Noise columns: joint propagation noise of [main, clones taken] plus the
/// measurement noise of the PRF augmentations.
inline constexpr int kNoiseCapacity =
    kMainSize + kSlotSize * kMaxClonesPerCycle + kSlotSize * kMaxAugmentationsPerCycle;  // 39

constexpr int slot_index(int slot) { return kMainSize + kSlotSize * slot; }

}  // namespace navbox::estimation
