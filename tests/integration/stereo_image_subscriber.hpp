// A subscriber of the stereo daemon's image topics in the test process: it
// keeps what the tests check of each sample (trigger_seq, size, encoding,
// density of valid disparities) in arrival order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "StereoImage.h"
#include "messages/dds_participant.hpp"
#include "messages/stereo_qos.hpp"

namespace navbox::stereo::test {

struct ReceivedImage {
  std::uint64_t trigger_seq = 0;
  std::uint32_t width = 0, height = 0, step = 0;
  std::string encoding, frame_id;
  std::size_t bytes = 0;
  double density_percent = 0.0;  ///< disparity: values != invalid_value; depth: finite values
  float fx_px = 0.0f, baseline_m = 0.0f, delta_d_px = 0.0f;
};

class StereoImageSubscriber {
 public:
  hal::Status open(std::uint32_t domain_id, const std::string& config_xml, std::int32_t history) {
    if (auto s = participant_.open(domain_id, config_xml); !s) return s;
    const link::LinkQosOptions qos{};
    for (auto [t, desc, reader] :
         {std::tuple{link::StereoTopic::kLeftRect, &navbox_msg_dds__StereoImage__desc,
                     &left_reader_},
          std::tuple{link::StereoTopic::kDisparity, &navbox_msg_dds__DisparityImage__desc,
                     &disparity_reader_},
          std::tuple{link::StereoTopic::kDepth, &navbox_msg_dds__StereoImage__desc,
                     &depth_reader_}}) {
      dds_entity_t topic = 0;
      if (auto s = participant_.create_topic(desc, link::topic_name(t), topic); !s) return s;
      const link::QosPtr q = link::stereo_reader_qos(t, qos, history);
      const dds_entity_t r = dds_create_reader(participant_.get(), topic, q.get(), nullptr);
      if (r < 0) return hal::Status::failure(hal::Errc::kIo, "dds_create_reader");
      reader->reset(r);
    }
    return hal::Status::success();
  }

  /// Takes whatever has arrived.
  void take() {
    take_images(left_reader_, left, false);
    take_images(depth_reader_, depth, true);
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    for (;;) {
      const dds_return_t n = dds_take(disparity_reader_.get(), samples, infos, 8, 8);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* d = static_cast<const navbox_msg_dds__DisparityImage_*>(samples[i]);
        ReceivedImage r = describe(d->image);
        const auto* v = reinterpret_cast<const std::int16_t*>(d->image.data._buffer);
        const std::size_t count = d->image.data._length / 2;
        r.density_percent =
            count == 0
                ? 0.0
                : 100.0 *
                      double(std::count_if(v, v + count,
                                           [&](std::int16_t x) { return x != d->invalid_value; })) /
                      double(count);
        r.fx_px = d->fx_px;
        r.baseline_m = d->baseline_m;
        r.delta_d_px = d->delta_d_px;
        disparity.push_back(r);
      }
      dds_return_loan(disparity_reader_.get(), samples, n);
    }
  }

  std::vector<ReceivedImage> left, disparity, depth;

 private:
  static ReceivedImage describe(const navbox_msg_dds__StereoImage_& s) {
    ReceivedImage r;
    r.trigger_seq = s.trigger_seq;
    r.width = s.width;
    r.height = s.height;
    r.step = s.step;
    r.encoding = s.encoding != nullptr ? s.encoding : "";
    r.frame_id = s.header.frame_id != nullptr ? s.header.frame_id : "";
    r.bytes = s.data._length;
    return r;
  }

  static void take_images(const link::DdsEntity& reader, std::vector<ReceivedImage>& out,
                          bool depth) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    for (;;) {
      const dds_return_t n = dds_take(reader.get(), samples, infos, 8, 8);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* s = static_cast<const navbox_msg_dds__StereoImage_*>(samples[i]);
        ReceivedImage r = describe(*s);
        if (depth) {
          std::size_t finite = 0;
          const std::size_t count = s->data._length / 4;
          for (std::size_t k = 0; k < count; ++k) {
            float v;
            std::memcpy(&v, s->data._buffer + 4 * k, 4);
            finite += std::isfinite(v) && v > 0.0f ? 1u : 0u;
          }
          r.density_percent = count == 0 ? 0.0 : 100.0 * double(finite) / double(count);
        }
        out.push_back(r);
      }
      dds_return_loan(reader.get(), samples, n);
    }
  }

  link::DdsParticipant participant_;
  link::DdsEntity left_reader_, disparity_reader_, depth_reader_;
};

}  // namespace navbox::stereo::test
