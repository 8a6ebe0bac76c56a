// Where the stereo daemon's frame pairs come from, in the manner of
// hal::Camera: a pair of frames of one camera trigger on loan from the
// source's own buffers until release(), the next one within a timeout, an
// end of stream for recordings. The daemon's loop (daemon/stereo_loop.hpp)
// knows only this interface: a recorded EuRoC sequence
// (euroc_frame_source.hpp), a live camera pair or the simulator's rendered
// cameras plug in behind it.
//
// A source hands over what it got; the loop checks it (size and pixel
// format against the calibration, trigger order, left and right of one
// trigger) and counts what it cannot use.
#pragma once

#include <cstdint>

#include "hal/interfaces/image_frame.hpp"

namespace navbox::stereo {

/// Both frames of one trigger. left.info / right.info carry each camera's
/// trigger_seq and exposure start (CLOCK_MONOTONIC for a live camera, the
/// recording's clock for a recording).
struct StereoFramePair {
  hal::ImageFrame left;   ///< cam0
  hal::ImageFrame right;  ///< cam1
  /// CLOCK_MONOTONIC [ns] of the trigger in this process: the exposure start
  /// of a live camera; for a recording, when its replay released the pair.
  /// The daemon's trigger-to-disparity latency is measured from it.
  std::int64_t trigger_monotonic_ns = 0;
};

enum class FrameSourceStatus {
  kPair,         ///< `pair` holds a pair on loan: release() it
  kTimeout,      ///< no pair within the timeout (a camera that stopped)
  kEndOfStream,  ///< a recording has no more pairs
  kError,        ///< a pair could not be read (error_detail() says why); later pairs may be fine
};

class StereoFrameSource {
 public:
  virtual ~StereoFrameSource() = default;

  /// The next pair within timeout_ns (< 0: wait as long as it takes, 0: poll).
  virtual FrameSourceStatus next(std::int64_t timeout_ns, StereoFramePair& pair) = 0;
  /// Gives the pair's buffers back to the source.
  virtual void release(const StereoFramePair& pair) = 0;

  /// Why the last next() returned kError ("" if it did not).
  [[nodiscard]] virtual const char* error_detail() const = 0;
  /// "euroc", "sim", ..., for reports.
  [[nodiscard]] virtual const char* name() const = 0;
};

}  // namespace navbox::stereo
