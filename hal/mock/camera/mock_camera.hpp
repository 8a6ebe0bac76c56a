// The mock camera port (like MockSpiDevice and mock::SpiChip): a camera with
// the fixed buffers and the loan rules of the real one, whose sensor is the
// simulated source attached through mock::CameraSource (sim/ renders the
// world for it). The stereo daemon and the drivers see a hal::Camera.
//
// With no source attached, open() fails with kNotFound, as for a camera
// that is not plugged in; a source rendering another format than the one
// asked for fails it with kUnsupported.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hal/interfaces/camera.hpp"

namespace navbox::mock {

/// A simulated camera behind a MockCamera: what its sensor sees.
class CameraSource {
 public:
  virtual ~CameraSource() = default;
  /// The format the source renders.
  [[nodiscard]] virtual hal::ImageFormat format() const = 0;
  /// Renders the next exposure into pixels (format().image_bytes() bytes)
  /// and fills info: trigger_seq, exposure_start_ns and the exposure used
  /// (frames_dropped_before is the port's). kTimeout: no exposure within
  /// timeout_ns (a source in virtual time answers at once).
  virtual hal::Status capture(std::int64_t timeout_ns, std::span<std::uint8_t> pixels,
                              hal::FrameInfo& info) = 0;
  /// The exposure for the frames that follow; applied: what the source takes.
  virtual hal::Status set_exposure(const hal::ExposureSettings& wanted,
                                   hal::ExposureSettings& applied) = 0;
};

struct MockCameraCounters {
  std::uint64_t frames = 0;
  std::uint64_t frames_dropped = 0;  ///< gaps in the source's trigger_seq
};

class MockCamera final : public hal::Camera {
 public:
  static constexpr std::uint32_t kMaxBuffers = 8;

  MockCamera() = default;
  explicit MockCamera(CameraSource& source) : source_(&source) {}
  MockCamera(const MockCamera&) = delete;
  MockCamera& operator=(const MockCamera&) = delete;

  /// The simulated sensor (nullptr: none). Attach before open().
  void attach(CameraSource* source) { source_ = source; }

  /// Allocates buffer_count (2..kMaxBuffers) buffers of `format`; the only
  /// allocation of the port. kNotFound: no source. kUnsupported: the source
  /// renders another format. kInvalidArgument: bad buffer count.
  hal::Status open(const hal::ImageFormat& format, std::uint32_t buffer_count = 4);

  [[nodiscard]] const hal::ImageFormat& format() const override { return format_; }
  hal::Status start() override;
  hal::Status stop() override;
  /// kInvalidArgument when every buffer is on loan (as V4L2 refuses a DQBUF
  /// with no buffer queued).
  hal::Status dequeue(std::int64_t timeout_ns, hal::ImageFrame& frame) override;
  hal::Status release(const hal::ImageFrame& frame) override;
  hal::Status set_exposure(const hal::ExposureSettings& wanted, hal::ExposureSettings& applied) override;

  [[nodiscard]] const MockCameraCounters& counters() const { return counters_; }

 private:
  CameraSource* source_ = nullptr;
  hal::ImageFormat format_{};
  std::vector<std::uint8_t> storage_;
  std::uint32_t buffer_count_ = 0;
  std::uint32_t on_loan_mask_ = 0;
  bool open_ = false;
  bool streaming_ = false;
  bool have_previous_ = false;
  std::uint64_t previous_seq_ = 0;
  MockCameraCounters counters_{};
};

}  // namespace navbox::mock
