// The stereo daemon's DDS output: rt/navbox/stereo/left_rect (mono8) and
// rt/navbox/stereo/disparity (16SC1, 1/16 px, -1 invalid) for every matched
// pair, rt/navbox/stereo/depth (32FC1 metres, +inf invalid) for every
// depth_every-th one (messages/msg/StereoImage.idl, QoS in
// messages/stereo_qos.hpp).
//
// The three samples and their data buffers are made once in open(); each
// publish() copies the images into them and writes them (dds_write
// serializes a copy, so the buffers are reused at once). navbox allocates
// nothing per frame here; Cyclone's write path does, inside libddsc: 4
// malloc/realloc calls per dds_write of these samples on the calling thread
// (the serialized copy is larger than Cyclone's 256-byte serdata pool).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "StereoImage.h"
#include "companion/stereo/daemon/stereo_output.hpp"
#include "hal/interfaces/status.hpp"
#include "messages/dds_participant.hpp"
#include "messages/stereo_qos.hpp"

namespace navbox::stereo {

struct StereoPublisherOptions {
  std::uint32_t domain_id = 0;
  std::string config_xml;  ///< "" : CYCLONEDDS_URI or Cyclone's defaults
  link::LinkQosOptions qos{};
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;       ///< rectified focal length
  double baseline_m = 0.0;  ///< rectified baseline
  int disparities = 128;    ///< the matcher searches 0 .. disparities - 1 px
  int depth_every = 5;      ///< depth for every Nth published pair (1: all)
};

struct StereoPublisherCounters {
  std::uint64_t left_rect = 0, disparity = 0, depth = 0;  ///< samples written
  std::uint64_t write_failures = 0;
};

class DdsStereoPublisher final : public StereoOutput {
 public:
  explicit DdsStereoPublisher(const StereoPublisherOptions& options);

  /// The participant, topics, writers and every buffer.
  hal::Status open();
  /// Cyclone's text for a failed open().
  [[nodiscard]] const char* error_detail() const { return participant_.error_detail(); }

  bool publish(const StereoResult& result) override;
  [[nodiscard]] const char* name() const override { return "dds"; }

  [[nodiscard]] const StereoPublisherCounters& counters() const { return counters_; }
  /// Waits up to timeout_s until left_rect and disparity each have a matched
  /// reader, then settle_s more (discovery completes in both directions
  /// independently; a best-effort sample sent before the reader knows the
  /// writer is lost). False when none came or `stop` was set.
  bool wait_for_readers(double timeout_s, const std::atomic<bool>& stop,
                        double settle_s = 0.2) const;
  /// Readers matched to the writer of topic t.
  [[nodiscard]] std::uint32_t matched_readers(link::StereoTopic t) const;

 private:
  void fill_header(navbox_msg_dds__StereoImage_& sample, const StereoResult& r) const;
  bool write(const link::DdsEntity& writer, const void* sample);

  StereoPublisherOptions options_;
  link::DdsParticipant participant_;
  link::DdsEntity left_writer_, disparity_writer_, depth_writer_;
  std::vector<std::uint8_t> left_bytes_, disparity_bytes_, depth_bytes_;
  navbox_msg_dds__StereoImage_ left_{};
  navbox_msg_dds__DisparityImage_ disparity_{};
  navbox_msg_dds__StereoImage_ depth_{};
  std::array<char, 16> frame_id_{"cam0_rect"};
  std::array<char, 8> mono8_{"mono8"}, disparity_encoding_{"16SC1"}, depth_encoding_{"32FC1"};
  std::uint64_t published_ = 0;
  StereoPublisherCounters counters_{};
};

}  // namespace navbox::stereo
