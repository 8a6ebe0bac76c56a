// A streaming camera: frames in trigger order from a fixed set of buffers
// allocated when the camera is opened (by each port's open()), so that
// dequeuing never allocates. A frame is on loan until release(); a camera
// whose buffers are all on loan cannot capture.
//
// The stereo pair is two cameras on one trigger line (a triggered MT9V034
// pair is two sensors, each its own device): the frames of one trigger carry
// the same FrameInfo::trigger_seq on both, and the trigger thread's
// TriggerEvent of that exposure is found by its timestamp, within half a
// trigger period of FrameInfo::exposure_start_ns.
//
// Errors follow hal/interfaces/status.hpp: kNotFound when the device is
// absent, kUnsupported when it cannot stream the format asked for (or lacks a
// control), kMalformed for a frame that cannot be used (wrong size, an error
// flagged by the device; the frame is requeued), kTimeout when no frame came,
// kClosed before open() or after a stop that ended streaming.
#pragma once

#include <cstdint>

#include "hal/interfaces/image_frame.hpp"
#include "hal/interfaces/status.hpp"

namespace navbox::hal {

class Camera {
 public:
  virtual ~Camera() = default;

  /// The format negotiated at open().
  [[nodiscard]] virtual const ImageFormat& format() const = 0;

  /// Starts and stops streaming. start() queues every buffer not on loan.
  virtual Status start() = 0;
  virtual Status stop() = 0;

  /// The next frame within timeout_ns (< 0: forever, 0: poll once). Never
  /// allocates. On failure `frame` is left unchanged and nothing is on loan.
  virtual Status dequeue(std::int64_t timeout_ns, ImageFrame& frame) = 0;
  /// Gives the frame's buffer back to the camera for a later capture.
  virtual Status release(const ImageFrame& frame) = 0;

  /// Sets integration time and gain for the frames that follow; `applied`
  /// receives what the device accepted (clamped to its range and steps).
  virtual Status set_exposure(const ExposureSettings& wanted, ExposureSettings& applied) = 0;
};

}  // namespace navbox::hal
