#include "companion/stereo/daemon/dds_stereo_publisher.hpp"

#include <time.h>

#include <bit>
#include <cstring>
#include <limits>

namespace navbox::stereo {
namespace {

void attach(dds_sequence_octet& seq, std::vector<std::uint8_t>& bytes) {
  seq._buffer = bytes.data();
  seq._length = seq._maximum = static_cast<std::uint32_t>(bytes.size());
  seq._release = false;  // ours: Cyclone never frees it
}

void shape(navbox_msg_dds__StereoImage_& s, int width_px, int height_px, int bytes_per_px,
           char* encoding, char* frame_id) {
  s.header.frame_id = frame_id;
  s.width = static_cast<std::uint32_t>(width_px);
  s.height = static_cast<std::uint32_t>(height_px);
  s.encoding = encoding;
  s.is_bigendian = std::endian::native == std::endian::big ? 1 : 0;
  s.step = static_cast<std::uint32_t>(width_px * bytes_per_px);
}

/// depth_m = fx * b / d for every valid disparity, +inf elsewhere.
void fill_depth(const DisparityX16View& d, double fx_baseline_px_m, float* out) {
  const float inf = std::numeric_limits<float>::infinity();
  const auto scale = static_cast<float>(fx_baseline_px_m * kDisparityScale);
  for (int y = 0; y < d.height_px; ++y) {
    const std::int16_t* row = d.row(y);
    float* o = out + std::size_t(y) * std::size_t(d.width_px);
    for (int x = 0; x < d.width_px; ++x) o[x] = row[x] > 0 ? scale / float(row[x]) : inf;
  }
}

}  // namespace

DdsStereoPublisher::DdsStereoPublisher(const StereoPublisherOptions& options) : options_(options) {}

hal::Status DdsStereoPublisher::open() {
  const int w = options_.width_px, h = options_.height_px;
  if (w <= 0 || h <= 0 || options_.depth_every < 1) {
    return hal::Status::failure(hal::Errc::kInvalidArgument,
                                "stereo publisher size or depth_every");
  }
  if (auto s = participant_.open(options_.domain_id, options_.config_xml); !s) return s;
  const std::size_t px = std::size_t(w) * std::size_t(h);
  left_bytes_.assign(px, 0);
  disparity_bytes_.assign(px * sizeof(std::int16_t), 0);
  depth_bytes_.assign(px * sizeof(float), 0);
  shape(left_, w, h, 1, mono8_.data(), frame_id_.data());
  shape(disparity_.image, w, h, 2, disparity_encoding_.data(), frame_id_.data());
  shape(depth_, w, h, 4, depth_encoding_.data(), frame_id_.data());
  attach(left_.data, left_bytes_);
  attach(disparity_.image.data, disparity_bytes_);
  attach(depth_.data, depth_bytes_);
  disparity_.fx_px = static_cast<float>(options_.fx_px);
  disparity_.baseline_m = static_cast<float>(options_.baseline_m);
  disparity_.min_disparity_px = 0.0f;
  disparity_.max_disparity_px = static_cast<float>(options_.disparities - 1);
  disparity_.delta_d_px = 1.0f / float(kDisparityScale);
  disparity_.invalid_value = kInvalidDisparityX16;

  struct Topic {
    link::StereoTopic topic;
    const dds_topic_descriptor_t* descriptor;
    link::DdsEntity* writer;
  };
  for (const Topic& t :
       {Topic{link::StereoTopic::kLeftRect, &navbox_msg_dds__StereoImage__desc, &left_writer_},
        Topic{link::StereoTopic::kDisparity, &navbox_msg_dds__DisparityImage__desc,
              &disparity_writer_},
        Topic{link::StereoTopic::kDepth, &navbox_msg_dds__StereoImage__desc, &depth_writer_}}) {
    dds_entity_t topic = 0;
    if (auto s = participant_.create_topic(t.descriptor, link::topic_name(t.topic), topic); !s)
      return s;
    const link::QosPtr q = link::stereo_writer_qos(t.topic, options_.qos);
    const dds_entity_t w_entity = dds_create_writer(participant_.get(), topic, q.get(), nullptr);
    if (w_entity < 0)
      return hal::Status::failure(hal::Errc::kIo, "dds_create_writer (stereo image)");
    t.writer->reset(w_entity);
  }
  return hal::Status::success();
}

void DdsStereoPublisher::fill_header(navbox_msg_dds__StereoImage_& s, const StereoResult& r) const {
  std::int64_t sec = r.exposure_start_ns / 1'000'000'000;
  std::int64_t nsec = r.exposure_start_ns % 1'000'000'000;
  if (nsec < 0) {
    nsec += 1'000'000'000;
    --sec;
  }
  s.header.stamp.sec = static_cast<std::int32_t>(sec);
  s.header.stamp.nanosec = static_cast<std::uint32_t>(nsec);
  s.trigger_seq = r.trigger_seq;
}

bool DdsStereoPublisher::write(const link::DdsEntity& writer, const void* sample) {
  if (dds_write(writer.get(), sample) < 0) {
    ++counters_.write_failures;
    return false;
  }
  return true;
}

bool DdsStereoPublisher::publish(const StereoResult& r) {
  const int w = options_.width_px, h = options_.height_px;
  if (r.left_rect.width_px != w || r.left_rect.height_px != h || r.disparity.width_px != w ||
      r.disparity.height_px != h) {
    ++counters_.write_failures;
    return false;
  }
  for (int y = 0; y < h; ++y) {
    std::memcpy(left_bytes_.data() + std::size_t(y) * std::size_t(w), r.left_rect.row(y),
                std::size_t(w));
    std::memcpy(disparity_bytes_.data() + std::size_t(y) * std::size_t(w) * 2, r.disparity.row(y),
                std::size_t(w) * 2);
  }
  fill_header(left_, r);
  fill_header(disparity_.image, r);
  bool ok = write(left_writer_, &left_);
  counters_.left_rect += ok ? 1 : 0;
  const bool disparity_ok = write(disparity_writer_, &disparity_);
  counters_.disparity += disparity_ok ? 1 : 0;
  ok = ok && disparity_ok;
  if (published_ % std::uint64_t(options_.depth_every) == 0) {
    fill_depth(r.disparity, options_.fx_px * options_.baseline_m,
               reinterpret_cast<float*>(depth_bytes_.data()));
    fill_header(depth_, r);
    const bool depth_ok = write(depth_writer_, &depth_);
    counters_.depth += depth_ok ? 1 : 0;
    ok = ok && depth_ok;
  }
  ++published_;
  return ok;
}

bool DdsStereoPublisher::wait_for_readers(double timeout_s, const std::atomic<bool>& stop,
                                          double settle_s) const {
  const auto sleep_s = [](double s) {
    const timespec ts{static_cast<time_t>(s),
                      static_cast<long>((s - double(static_cast<time_t>(s))) * 1e9)};
    nanosleep(&ts, nullptr);
  };
  for (double waited_s = 0.0;; waited_s += 0.01) {
    if (matched_readers(link::StereoTopic::kLeftRect) > 0 &&
        matched_readers(link::StereoTopic::kDisparity) > 0) {
      sleep_s(settle_s);
      return true;
    }
    if (waited_s >= timeout_s || stop.load(std::memory_order_relaxed)) return false;
    sleep_s(0.01);
  }
}

std::uint32_t DdsStereoPublisher::matched_readers(link::StereoTopic t) const {
  const link::DdsEntity& w = t == link::StereoTopic::kLeftRect    ? left_writer_
                             : t == link::StereoTopic::kDisparity ? disparity_writer_
                                                                  : depth_writer_;
  if (!w.valid()) return 0;
  dds_publication_matched_status_t m{};
  return dds_get_publication_matched_status(w.get(), &m) == DDS_RETCODE_OK ? m.current_count : 0;
}

}  // namespace navbox::stereo
