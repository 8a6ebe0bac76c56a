// GPIO uAPI v2: the line request structure, the record parser, and
// GpioV2EdgeInput through its fd boundary (a pipe fed with synthetic
// gpio_v2_line_event records: this kernel has no gpio-sim).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "hal/linux/gpio_v2_edge_input.hpp"
#include "hal/linux/gpio_v2_line_request.hpp"
#include "hal/linux/monotonic_deadline.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::hal::linux_port {
namespace {

gpio_v2_line_event make_event(std::uint64_t t_ns, std::uint32_t id, std::uint32_t offset,
                              std::uint32_t seqno, std::uint32_t line_seqno) {
  gpio_v2_line_event e{};
  e.timestamp_ns = t_ns;
  e.id = id;
  e.offset = offset;
  e.seqno = seqno;
  e.line_seqno = line_seqno;
  return e;
}

class Pipe {
 public:
  Pipe() { EXPECT_EQ(::pipe2(fds_, O_CLOEXEC), 0); }
  ~Pipe() {
    close_writer();
    if (fds_[0] >= 0) ::close(fds_[0]);
  }
  int take_reader() { return std::exchange(fds_[0], -1); }
  void write_bytes(const void* p, std::size_t n) {
    ASSERT_EQ(::write(fds_[1], p, n), static_cast<ssize_t>(n));
  }
  void write_events(const std::vector<gpio_v2_line_event>& events) {
    write_bytes(events.data(), events.size() * sizeof(gpio_v2_line_event));
  }
  void close_writer() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    fds_[1] = -1;
  }

 private:
  int fds_[2] = {-1, -1};
};

constexpr std::array<std::uint32_t, 2> kLines{3, 17};

TEST(HalLinuxGpioV2, DecodesOneRecord) {
  const auto raw = make_event(123'456'789, GPIO_V2_LINE_EVENT_FALLING_EDGE, 17, 4, 2);
  std::array<std::uint8_t, kGpioV2EventBytes> bytes{};
  std::memcpy(bytes.data(), &raw, sizeof raw);
  EdgeEvent e;
  ASSERT_TRUE(decode_gpio_v2_event(bytes, e).ok());
  EXPECT_EQ(e.t_ns, 123'456'789);
  EXPECT_EQ(e.edge, Edge::kFalling);
  EXPECT_EQ(e.line, 17u);
  EXPECT_EQ(e.seqno, 4u);
  EXPECT_EQ(e.line_seqno, 2u);
  static_assert(kGpioV2EventBytes == 48, "uAPI v2 record size");
}

TEST(HalLinuxGpioV2, BuildsTheLineRequest) {
  GpioV2LineOptions opt{.offsets = kLines,
                        .rising = true,
                        .falling = true,
                        .debounce_us = 50,
                        .event_buffer_size = 64,
                        .consumer = "navbox-trigger"};
  gpio_v2_line_request req{};
  ASSERT_TRUE(build_gpio_v2_line_request(opt, req).ok());
  EXPECT_EQ(req.num_lines, 2u);
  EXPECT_EQ(req.offsets[0], 3u);
  EXPECT_EQ(req.offsets[1], 17u);
  EXPECT_EQ(req.config.flags, GPIO_V2_LINE_FLAG_INPUT | GPIO_V2_LINE_FLAG_EDGE_RISING |
                                  GPIO_V2_LINE_FLAG_EDGE_FALLING);
  EXPECT_EQ(req.config.flags &
                (GPIO_V2_LINE_FLAG_EVENT_CLOCK_REALTIME | GPIO_V2_LINE_FLAG_EVENT_CLOCK_HTE),
            0u)
      << "timestamps must stay on CLOCK_MONOTONIC";
  ASSERT_EQ(req.config.num_attrs, 1u);
  EXPECT_EQ(req.config.attrs[0].attr.id, GPIO_V2_LINE_ATTR_ID_DEBOUNCE);
  EXPECT_EQ(req.config.attrs[0].attr.debounce_period_us, 50u);
  EXPECT_EQ(req.config.attrs[0].mask, 0b11u);
  EXPECT_EQ(req.event_buffer_size, 64u);
  EXPECT_STREQ(req.consumer, "navbox-trigger");

  opt.debounce_us = 0;
  opt.falling = false;
  ASSERT_TRUE(build_gpio_v2_line_request(opt, req).ok());
  EXPECT_EQ(req.config.num_attrs, 0u);
  EXPECT_EQ(req.config.flags, GPIO_V2_LINE_FLAG_INPUT | GPIO_V2_LINE_FLAG_EDGE_RISING);
}

TEST(HalLinuxGpioV2, RejectsBadRequests) {
  gpio_v2_line_request req{};
  EXPECT_EQ(build_gpio_v2_line_request(GpioV2LineOptions{}, req).code, Errc::kInvalidArgument);
  const std::array<std::uint32_t, 2> dup{5, 5};
  EXPECT_EQ(build_gpio_v2_line_request(GpioV2LineOptions{.offsets = dup}, req).code,
            Errc::kInvalidArgument);
  EXPECT_EQ(build_gpio_v2_line_request(
                GpioV2LineOptions{.offsets = kLines, .rising = false, .falling = false}, req)
                .code,
            Errc::kInvalidArgument);
  std::array<std::uint32_t, GPIO_V2_LINES_MAX + 1> many{};
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = static_cast<std::uint32_t>(i);
  EXPECT_EQ(build_gpio_v2_line_request(GpioV2LineOptions{.offsets = many}, req).code,
            Errc::kInvalidArgument);
}

TEST(HalLinuxGpioV2, MissingChipAndNonChipNode) {
  GpioV2EdgeInput in;
  Status s =
      in.open(GpioV2LineOptions{.chip_path = "/dev/gpiochip-navbox-missing", .offsets = kLines});
  EXPECT_EQ(s.code, Errc::kNotFound);
  EXPECT_NE(std::string_view(s.what).find("/dev/gpiochip"), std::string_view::npos);
  s = in.open(GpioV2LineOptions{.chip_path = "/dev/null", .offsets = kLines});
  EXPECT_EQ(s.code, Errc::kUnsupported);
  EXPECT_EQ(s.sys_errno, ENOTTY);
  EdgeEvent e;
  EXPECT_EQ(in.wait_edge(0, e).code, Errc::kClosed);
}

TEST(HalLinuxGpioV2, SeveralEventsPerRead) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), kLines);
  pipe.write_events({make_event(100, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 1, 1),
                     make_event(200, GPIO_V2_LINE_EVENT_FALLING_EDGE, 17, 2, 1),
                     make_event(300, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 3, 2)});
  EdgeEvent e;
  ASSERT_TRUE(in.wait_edge(100'000'000, e).ok());
  EXPECT_EQ(e.t_ns, 100);
  EXPECT_EQ(e.edge, Edge::kRising);
  ASSERT_TRUE(in.wait_edge(0, e).ok());
  EXPECT_EQ(e.t_ns, 200);
  EXPECT_EQ(e.line, 17u);
  EXPECT_EQ(e.edge, Edge::kFalling);
  ASSERT_TRUE(in.wait_edge(0, e).ok());
  EXPECT_EQ(e.t_ns, 300);
  EXPECT_EQ(e.line_seqno, 2u);
  EXPECT_EQ(in.wait_edge(0, e).code, Errc::kTimeout);
  EXPECT_EQ(in.counters().events, 3u);
  EXPECT_EQ(in.counters().lost_events, 0u);
}

TEST(HalLinuxGpioV2, PartialRecordsAreMalformedAfterTheWholeOnes) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), kLines);
  EdgeEvent e;
  // A read shorter than one record.
  const auto a = make_event(10, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 1, 1);
  pipe.write_bytes(&a, 20);
  EXPECT_EQ(in.wait_edge(100'000'000, e).code, Errc::kMalformed);
  // One and a half records: the whole one first, then the short one.
  std::array<std::uint8_t, 72> bytes{};
  const auto b = make_event(20, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 2, 2);
  std::memcpy(bytes.data(), &b, sizeof b);
  pipe.write_bytes(bytes.data(), bytes.size());
  ASSERT_TRUE(in.wait_edge(100'000'000, e).ok());
  EXPECT_EQ(e.t_ns, 20);
  EXPECT_EQ(in.wait_edge(0, e).code, Errc::kMalformed);
  EXPECT_EQ(in.counters().partial_records, 2u);
  // The stream goes on with whole records.
  pipe.write_events({make_event(30, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 3, 3)});
  ASSERT_TRUE(in.wait_edge(100'000'000, e).ok());
  EXPECT_EQ(e.t_ns, 30);
}

TEST(HalLinuxGpioV2, GarbageIdsAndUnknownLinesAreCountedAndDropped) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), kLines);
  pipe.write_events({make_event(1, 0, 3, 1, 1), make_event(2, 7, 3, 2, 2),
                     make_event(3, GPIO_V2_LINE_EVENT_RISING_EDGE, 4, 3, 1),
                     make_event(4, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 4, 3)});
  EdgeEvent e;
  EXPECT_EQ(in.wait_edge(100'000'000, e).code, Errc::kMalformed);
  EXPECT_EQ(in.wait_edge(0, e).code, Errc::kMalformed);
  EXPECT_EQ(in.wait_edge(0, e).code, Errc::kMalformed);
  ASSERT_TRUE(in.wait_edge(0, e).ok());
  EXPECT_EQ(e.t_ns, 4);
  EXPECT_EQ(in.counters().bad_ids, 2u);
  EXPECT_EQ(in.counters().unknown_lines, 1u);
  EXPECT_EQ(in.counters().events, 1u);
  EXPECT_EQ(in.counters().lost_events, 3u)
      << "first accepted seqno 4: events 1..3 never delivered as edges";
}

TEST(HalLinuxGpioV2, SeqnoGapsCountLostEventsAndBackwardsIsRejected) {
  GpioV2EventParser parser;
  parser.set_lines(kLines);
  auto parse = [&](std::uint32_t seqno) {
    const auto raw = make_event(seqno, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, seqno, seqno);
    std::array<std::uint8_t, kGpioV2EventBytes> bytes{};
    std::memcpy(bytes.data(), &raw, sizeof raw);
    EdgeEvent e;
    return parser.parse(bytes, e);
  };
  EXPECT_TRUE(parse(1).ok());
  EXPECT_TRUE(parse(2).ok());
  EXPECT_TRUE(parse(5).ok());
  EXPECT_EQ(parser.counters().lost_events, 2u);
  EXPECT_EQ(parse(5).code, Errc::kMalformed);
  EXPECT_EQ(parse(3).code, Errc::kMalformed);
  EXPECT_EQ(parser.counters().seqno_backwards, 2u);
  EXPECT_TRUE(parse(6).ok());
  EXPECT_EQ(parser.counters().lost_events, 2u);
  EXPECT_EQ(parser.counters().events, 4u);
}

TEST(HalLinuxGpioV2, SeqnoWrapIsNotALoss) {
  GpioV2EventParser parser;
  auto parse = [&](std::uint32_t seqno) {
    const auto raw = make_event(1, GPIO_V2_LINE_EVENT_RISING_EDGE, 0, seqno, 1);
    std::array<std::uint8_t, kGpioV2EventBytes> bytes{};
    std::memcpy(bytes.data(), &raw, sizeof raw);
    EdgeEvent e;
    return parser.parse(bytes, e);
  };
  EXPECT_TRUE(parse(0xFFFF'FFFEu).ok());
  const std::uint64_t lost = parser.counters().lost_events;
  EXPECT_TRUE(parse(0xFFFF'FFFFu).ok());
  EXPECT_TRUE(parse(0u).ok());
  EXPECT_TRUE(parse(1u).ok());
  EXPECT_EQ(parser.counters().lost_events, lost);
}

TEST(HalLinuxGpioV2, TimeoutsAndBlockingWait) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), kLines);
  EdgeEvent e;
  const std::int64_t t0 = monotonic_now_ns();
  EXPECT_EQ(in.wait_edge(5'000'000, e).code, Errc::kTimeout);
  const std::int64_t waited = monotonic_now_ns() - t0;
  EXPECT_GE(waited, 5'000'000);
  EXPECT_LT(waited, 200'000'000);

  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    pipe.write_events({make_event(77, GPIO_V2_LINE_EVENT_RISING_EDGE, 17, 1, 1)});
  });
  const Status s = in.wait_edge(-1, e);  // forever
  writer.join();
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(e.t_ns, 77);
}

TEST(HalLinuxGpioV2, EndOfFileIsClosed) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), {});
  pipe.close_writer();
  EdgeEvent e;
  EXPECT_EQ(in.wait_edge(100'000'000, e).code, Errc::kClosed);
}

TEST(HalLinuxGpioV2, WaitEdgeDoesNotAllocate) {
  Pipe pipe;
  GpioV2EdgeInput in;
  in.adopt_line_fd(pipe.take_reader(), kLines);
  pipe.write_events(
      {make_event(1, GPIO_V2_LINE_EVENT_RISING_EDGE, 3, 1, 1), make_event(2, 9, 3, 2, 2)});
  EdgeEvent e;
  executive::AllocationScope scope;
  const Status a = in.wait_edge(100'000'000, e);
  const Status b = in.wait_edge(0, e);
  const Status c = in.wait_edge(0, e);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(a.ok());
  EXPECT_EQ(b.code, Errc::kMalformed);
  EXPECT_EQ(c.code, Errc::kTimeout);
}

}  // namespace
}  // namespace navbox::hal::linux_port
