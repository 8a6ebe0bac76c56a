// SocketCAN: frame codec, the kernel's filter rule, error-frame decoding,
// the rtnetlink restart message, and SocketCan through its fd boundary (a
// socketpair(AF_UNIX, SOCK_SEQPACKET) carrying struct can_frame records:
// this kernel has no CAN, not even vcan).
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <string_view>

#include "hal/linux/can_error_frame.hpp"
#include "hal/linux/can_frame_codec.hpp"
#include "hal/linux/can_restart_request.hpp"
#include "hal/linux/monotonic_deadline.hpp"
#include "hal/linux/rx_queue_overflow.hpp"
#include "hal/linux/socket_can.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::hal::linux_port {
namespace {

CanFrame data_frame(std::uint32_t id, bool extended, std::uint8_t dlc, std::uint8_t first = 0) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(first + i);
  return f;
}

can_frame error_frame(canid_t classes, std::uint8_t d1 = 0, std::uint8_t tec = 0,
                      std::uint8_t rec = 0) {
  can_frame raw{};
  raw.can_id = CAN_ERR_FLAG | classes;
  raw.len = CAN_ERR_DLC;
  raw.data[1] = d1;
  raw.data[6] = tec;
  raw.data[7] = rec;
  return raw;
}

// ---------------------------------------------------------------- codec

TEST(HalLinuxCanCodec, RoundTripsStandardExtendedAndRemote) {
  for (const CanFrame& f : {data_frame(0x123, false, 8, 1), data_frame(0x1ABCDE12, true, 3, 9),
                            data_frame(0x7FF, false, 0)}) {
    can_frame raw{};
    ASSERT_TRUE(encode_can_frame(f, raw).ok());
    CanFrame back;
    ASSERT_TRUE(decode_can_frame(raw, back).ok());
    EXPECT_EQ(back.id, f.id);
    EXPECT_EQ(back.extended, f.extended);
    EXPECT_EQ(back.dlc, f.dlc);
    EXPECT_EQ(back.data, f.data);
  }
  CanFrame rtr = data_frame(0x55, false, 4);
  rtr.remote = true;
  can_frame raw{};
  ASSERT_TRUE(encode_can_frame(rtr, raw).ok());
  EXPECT_EQ(raw.can_id, 0x55u | CAN_RTR_FLAG);
  EXPECT_EQ(raw.len, 4);
  EXPECT_EQ(raw.data[0], 0) << "a remote frame carries no data";
  CanFrame back;
  ASSERT_TRUE(decode_can_frame(raw, back).ok());
  EXPECT_TRUE(back.remote);
  EXPECT_EQ(back.dlc, 4);

  ASSERT_TRUE(encode_can_frame(data_frame(0x1ABCDE12, true, 1), raw).ok());
  EXPECT_EQ(raw.can_id, 0x1ABCDE12u | CAN_EFF_FLAG);
}

TEST(HalLinuxCanCodec, RejectsBadFrames) {
  can_frame raw{};
  EXPECT_EQ(encode_can_frame(data_frame(0x800, false, 1), raw).code, Errc::kInvalidArgument);
  EXPECT_EQ(encode_can_frame(data_frame(0x20000000, true, 1), raw).code, Errc::kInvalidArgument);
  EXPECT_EQ(encode_can_frame(data_frame(0x10, false, 9), raw).code, Errc::kInvalidArgument);
  CanFrame out;
  raw = {};
  raw.can_id = 0x123;
  raw.len = 9;
  EXPECT_EQ(decode_can_frame(raw, out).code, Errc::kMalformed);
  raw.len = 1;
  raw.can_id = 0x1234;  // standard frame with bits above 11
  EXPECT_EQ(decode_can_frame(raw, out).code, Errc::kMalformed);
  EXPECT_EQ(decode_can_frame(error_frame(CAN_ERR_BUSOFF), out).code, Errc::kMalformed);
}

// ---------------------------------------------------------------- filters

TEST(HalLinuxCanFilter, KernelRuleWithIdentifierKinds) {
  const std::array<CanFilter, 1> std_filter{CanFilter{0x100, 0x700, false}};
  EXPECT_TRUE(accepts(std_filter, data_frame(0x123, false, 1)));
  EXPECT_TRUE(accepts(std_filter, data_frame(0x1FF, false, 1)));
  EXPECT_FALSE(accepts(std_filter, data_frame(0x200, false, 1)));
  EXPECT_FALSE(accepts(std_filter, data_frame(0x123, true, 1))) << "kinds must match";
  CanFrame rtr = data_frame(0x150, false, 0);
  rtr.remote = true;
  EXPECT_TRUE(accepts(std_filter, rtr)) << "the mask leaves RTR open";

  const std::array<CanFilter, 2> two{CanFilter{0x18FF0000, 0x1FFF0000, true},
                                     CanFilter{0x042, 0x7FF, false}};
  EXPECT_TRUE(accepts(two, data_frame(0x18FF1234, true, 1)));
  EXPECT_FALSE(accepts(two, data_frame(0x18FE1234, true, 1)));
  EXPECT_TRUE(accepts(two, data_frame(0x042, false, 1)));
  EXPECT_FALSE(accepts(two, data_frame(0x043, false, 1)));
  EXPECT_FALSE(accepts(two, data_frame(0x042, true, 1)));

  EXPECT_TRUE(accepts({}, data_frame(0x1ABCDE12, true, 1))) << "no filter: accept all";
  const std::array<CanFilter, 1> bad{CanFilter{0x800, 0x7FF, false}};
  EXPECT_FALSE(accepts(bad, data_frame(0x000, false, 1)));

  can_filter k{};
  ASSERT_TRUE(to_kernel_filter(two[0], k).ok());
  EXPECT_EQ(k.can_id, 0x18FF0000u | CAN_EFF_FLAG);
  EXPECT_EQ(k.can_mask, 0x1FFF0000u | CAN_EFF_FLAG);
  EXPECT_EQ(to_kernel_filter(bad[0], k).code, Errc::kInvalidArgument);
}

// ---------------------------------------------------------------- error frames

TEST(HalLinuxCanErrors, ControllerStatesAndCounters) {
  CanStatus st;
  CanErrorDetails d;
  EXPECT_FALSE(account_can_error_frame(can_frame{}, st, d));
  ASSERT_TRUE(account_can_error_frame(
      error_frame(CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_TX_WARNING, 97, 3), st, d));
  EXPECT_EQ(st.state, CanState::kErrorWarning);
  EXPECT_EQ(st.tx_error_counter, 97);
  EXPECT_EQ(st.rx_error_counter, 3);
  account_can_error_frame(
      error_frame(CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_RX_PASSIVE, 100, 130), st, d);
  EXPECT_EQ(st.state, CanState::kErrorPassive);
  EXPECT_EQ(st.rx_error_counter, 130);
  account_can_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), st, d);
  EXPECT_EQ(st.state, CanState::kErrorActive);
  account_can_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW), st, d);
  EXPECT_EQ(st.rx_overflows, 1u);

  can_frame arb = error_frame(CAN_ERR_LOSTARB);
  arb.data[0] = 5;
  account_can_error_frame(arb, st, d);
  EXPECT_EQ(d.lost_arbitration, 1u);
  can_frame prot = error_frame(CAN_ERR_PROT | CAN_ERR_BUSERROR);
  prot.data[2] = CAN_ERR_PROT_STUFF;
  prot.data[3] = CAN_ERR_PROT_LOC_DATA;
  account_can_error_frame(prot, st, d);
  EXPECT_EQ(d.protocol_violations, 1u);
  EXPECT_EQ(d.bus_errors, 1u);
  EXPECT_EQ(d.last_protocol_type, CAN_ERR_PROT_STUFF);
  EXPECT_EQ(d.last_protocol_location, CAN_ERR_PROT_LOC_DATA);
  account_can_error_frame(error_frame(CAN_ERR_ACK | CAN_ERR_TX_TIMEOUT | CAN_ERR_TRX), st, d);
  EXPECT_EQ(d.no_ack, 1u);
  EXPECT_EQ(d.tx_timeouts, 1u);
  EXPECT_EQ(d.transceiver_errors, 1u);
  EXPECT_EQ(st.error_frames, 7u);
}

TEST(HalLinuxCanErrors, BusOffCountedOncePerEntryAndLeftOnlyByRestart) {
  CanStatus st;
  CanErrorDetails d;
  account_can_error_frame(error_frame(CAN_ERR_BUSOFF), st, d);
  account_can_error_frame(error_frame(CAN_ERR_BUSOFF), st, d);
  EXPECT_EQ(st.state, CanState::kBusOff);
  EXPECT_EQ(st.bus_off_count, 1u);
  account_can_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), st, d);
  EXPECT_EQ(st.state, CanState::kBusOff) << "only a restart leaves bus-off";
  account_can_error_frame(error_frame(CAN_ERR_RESTARTED), st, d);
  EXPECT_EQ(st.state, CanState::kErrorActive);
  EXPECT_EQ(d.restarts, 1u);
  account_can_error_frame(error_frame(CAN_ERR_BUSOFF), st, d);
  EXPECT_EQ(st.bus_off_count, 2u);
}

// ---------------------------------------------------------------- rtnetlink restart

/// Finds attribute `type` (NLA_TYPE_MASK applied) in [begin, end).
const nlattr* find_attr(const std::uint8_t* begin, const std::uint8_t* end, std::uint16_t type) {
  while (begin + NLA_HDRLEN <= end) {
    nlattr a{};
    std::memcpy(&a, begin, sizeof a);
    if (a.nla_len < NLA_HDRLEN || begin + a.nla_len > end) return nullptr;
    if ((a.nla_type & NLA_TYPE_MASK) == type) return reinterpret_cast<const nlattr*>(begin);
    begin += NLA_ALIGN(a.nla_len);
  }
  return nullptr;
}

TEST(HalLinuxCanRestart, RequestCarriesIflaCanRestartInsideInfoData) {
  alignas(nlmsghdr) std::array<std::uint8_t, kCanRestartRequestCapacity> buf{};
  const std::size_t len = build_can_restart_request(7, 42, buf);
  ASSERT_GT(len, 0u);
  nlmsghdr h{};
  std::memcpy(&h, buf.data(), sizeof h);
  EXPECT_EQ(h.nlmsg_len, len);
  EXPECT_EQ(h.nlmsg_type, RTM_NEWLINK);
  EXPECT_EQ(h.nlmsg_flags, NLM_F_REQUEST | NLM_F_ACK);
  EXPECT_EQ(h.nlmsg_seq, 42u);
  ifinfomsg info{};
  std::memcpy(&info, buf.data() + NLMSG_HDRLEN, sizeof info);
  EXPECT_EQ(info.ifi_index, 7);
  const std::uint8_t* end = buf.data() + len;
  const auto* linkinfo = find_attr(buf.data() + NLMSG_SPACE(sizeof(ifinfomsg)), end, IFLA_LINKINFO);
  ASSERT_NE(linkinfo, nullptr);
  const auto* li = reinterpret_cast<const std::uint8_t*>(linkinfo);
  const auto* kind = find_attr(li + NLA_HDRLEN, li + linkinfo->nla_len, IFLA_INFO_KIND);
  ASSERT_NE(kind, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(kind) + NLA_HDRLEN, "can");
  const auto* data = find_attr(li + NLA_HDRLEN, li + linkinfo->nla_len, IFLA_INFO_DATA);
  ASSERT_NE(data, nullptr);
  const auto* dp = reinterpret_cast<const std::uint8_t*>(data);
  const auto* restart = find_attr(dp + NLA_HDRLEN, dp + data->nla_len, IFLA_CAN_RESTART);
  ASSERT_NE(restart, nullptr);
  std::uint32_t value = 0;
  std::memcpy(&value, reinterpret_cast<const std::uint8_t*>(restart) + NLA_HDRLEN, sizeof value);
  EXPECT_EQ(value, 1u);
  EXPECT_EQ(build_can_restart_request(7, 42, std::span(buf).first(8)), 0u);
}

std::array<std::uint8_t, 64> ack(std::uint32_t seq, int error) {
  std::array<std::uint8_t, 64> a{};
  nlmsghdr h{};
  h.nlmsg_len = NLMSG_LENGTH(sizeof(nlmsgerr));
  h.nlmsg_type = NLMSG_ERROR;
  h.nlmsg_seq = seq;
  nlmsgerr e{};
  e.error = error;
  std::memcpy(a.data(), &h, sizeof h);
  std::memcpy(a.data() + NLMSG_HDRLEN, &e, sizeof e);
  return a;
}

TEST(HalLinuxCanRestart, ParsesAcknowledgements) {
  EXPECT_TRUE(parse_netlink_ack(ack(3, 0), 3).ok());
  EXPECT_EQ(parse_netlink_ack(ack(3, -EBUSY), 3).code, Errc::kInvalidArgument);
  EXPECT_EQ(parse_netlink_ack(ack(3, -EPERM), 3).code, Errc::kPermission);
  EXPECT_EQ(parse_netlink_ack(ack(3, -EOPNOTSUPP), 3).code, Errc::kUnsupported);
  EXPECT_EQ(parse_netlink_ack(ack(4, 0), 3).code, Errc::kMalformed);
  const auto a = ack(3, 0);
  EXPECT_EQ(parse_netlink_ack(std::span(a).first(10), 3).code, Errc::kMalformed);
}

TEST(HalLinuxCanRestart, RealRtnetlinkRefusesANonCanInterface) {
  const unsigned lo = if_nametoindex("lo");
  ASSERT_GT(lo, 0u);
  SocketCan can;
  int sv[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv), 0);
  ::close(sv[1]);
  can.adopt_fd(sv[0], static_cast<int>(lo));
  const Status s = can.recover();
  EXPECT_EQ(s.code, Errc::kUnsupported) << s.what << " errno " << s.sys_errno;
  EXPECT_EQ(s.sys_errno, EOPNOTSUPP);
}

// ---------------------------------------------------------------- SocketCan over a socketpair

class HalLinuxSocketCanPair : public ::testing::Test {
 protected:
  void SetUp() override {
    int sv[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv), 0);
    can_.adopt_fd(sv[0]);
    peer_ = sv[1];
  }
  void TearDown() override {
    if (peer_ >= 0) ::close(peer_);
  }
  void peer_send(const can_frame& raw) {
    ASSERT_EQ(::send(peer_, &raw, sizeof raw, 0), static_cast<ssize_t>(sizeof raw));
  }
  void peer_send(const CanFrame& f) {
    can_frame raw{};
    ASSERT_TRUE(encode_can_frame(f, raw).ok());
    peer_send(raw);
  }
  SocketCan can_;
  int peer_ = -1;
};

TEST_F(HalLinuxSocketCanPair, ReceivesDataFramesAndAccountsErrorFramesOnTheWay) {
  peer_send(error_frame(CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_TX_WARNING, 99, 0));
  peer_send(data_frame(0x123, false, 2, 7));
  CanFrame rtr = data_frame(0x7FF, false, 1);
  rtr.remote = true;
  peer_send(rtr);
  peer_send(data_frame(0x1ABCDE12, true, 8, 1));
  CanFrame f;
  ASSERT_TRUE(can_.receive(f, 100'000'000).ok());
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_EQ(f.data[1], 8);
  EXPECT_EQ(can_.status().state, CanState::kErrorWarning);
  EXPECT_EQ(can_.status().tx_error_counter, 99);
  ASSERT_TRUE(can_.receive(f, 0).ok());
  EXPECT_TRUE(f.remote);
  ASSERT_TRUE(can_.receive(f, 0).ok());
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, 0x1ABCDE12u);
  EXPECT_EQ(can_.receive(f, 1'000'000).code, Errc::kTimeout);
  EXPECT_EQ(can_.counters().frames_received, 3u);
  EXPECT_EQ(can_.status().error_frames, 1u);
}

TEST_F(HalLinuxSocketCanPair, OnlyErrorFramesMeansTimeout) {
  peer_send(error_frame(CAN_ERR_LOSTARB));
  peer_send(error_frame(CAN_ERR_PROT));
  CanFrame f;
  EXPECT_EQ(can_.receive(f, 2'000'000).code, Errc::kTimeout);
  EXPECT_EQ(can_.counters().errors.lost_arbitration, 1u);
  EXPECT_EQ(can_.counters().errors.protocol_violations, 1u);
}

TEST_F(HalLinuxSocketCanPair, SendsEncodedFrames) {
  ASSERT_TRUE(can_.send(data_frame(0x18FF5001, true, 4, 0xA0), 10'000'000).ok());
  can_frame raw{};
  ASSERT_EQ(::recv(peer_, &raw, sizeof raw, 0), static_cast<ssize_t>(sizeof raw));
  EXPECT_EQ(raw.can_id, 0x18FF5001u | CAN_EFF_FLAG);
  EXPECT_EQ(raw.len, 4);
  EXPECT_EQ(raw.data[3], 0xA3);
  EXPECT_EQ(can_.send(data_frame(0x900, false, 1), 0).code, Errc::kInvalidArgument);
  EXPECT_EQ(can_.counters().frames_sent, 1u);
}

TEST_F(HalLinuxSocketCanPair, BusOffRefusesSendUntilRestarted) {
  peer_send(error_frame(CAN_ERR_BUSOFF));
  CanFrame f;
  EXPECT_EQ(can_.receive(f, 1'000'000).code, Errc::kTimeout);
  EXPECT_EQ(can_.status().state, CanState::kBusOff);
  EXPECT_EQ(can_.status().bus_off_count, 1u);
  EXPECT_EQ(can_.send(data_frame(0x10, false, 1), 1'000'000).code, Errc::kBusOff);
  EXPECT_EQ(can_.recover().code, Errc::kUnsupported) << "adopted without an interface";
  peer_send(error_frame(CAN_ERR_RESTARTED));
  peer_send(data_frame(0x11, false, 1));
  ASSERT_TRUE(can_.receive(f, 100'000'000).ok());
  EXPECT_EQ(f.id, 0x11u);
  EXPECT_EQ(can_.status().state, CanState::kErrorActive);
  EXPECT_TRUE(can_.send(data_frame(0x10, false, 1), 10'000'000).ok());
}

TEST_F(HalLinuxSocketCanPair, UserSpaceFiltersFollowTheKernelRule) {
  const std::array<CanFilter, 1> filters{CanFilter{0x100, 0x700, false}};
  ASSERT_TRUE(can_.set_filters(filters).ok());
  peer_send(data_frame(0x200, false, 1));
  peer_send(data_frame(0x123, true, 1));
  peer_send(data_frame(0x1AB, false, 1));
  CanFrame f;
  ASSERT_TRUE(can_.receive(f, 100'000'000).ok());
  EXPECT_EQ(f.id, 0x1ABu);
  EXPECT_FALSE(f.extended);
  EXPECT_EQ(can_.counters().filtered_out, 2u);
  std::array<CanFilter, SocketCan::kMaxFilters + 1> many{};
  EXPECT_EQ(can_.set_filters(many).code, Errc::kInvalidArgument);
  const std::array<CanFilter, 1> bad{CanFilter{0x800, 0, false}};
  EXPECT_EQ(can_.set_filters(bad).code, Errc::kInvalidArgument);
  ASSERT_TRUE(can_.set_filters({}).ok());
  peer_send(data_frame(0x200, false, 1));
  ASSERT_TRUE(can_.receive(f, 100'000'000).ok());
  EXPECT_EQ(f.id, 0x200u);
}

TEST_F(HalLinuxSocketCanPair, WrongSizedRecordsAreMalformedAndPeerCloseIsClosed) {
  const std::array<std::uint8_t, 10> shorty{};
  ASSERT_EQ(::send(peer_, shorty.data(), shorty.size(), 0), 10);
  std::array<std::uint8_t, 72> fd_frame{};  // a CAN FD-sized record
  ASSERT_EQ(::send(peer_, fd_frame.data(), fd_frame.size(), 0), 72);
  can_frame bad_len{};
  bad_len.can_id = 0x5;
  bad_len.len = 12;
  peer_send(bad_len);
  CanFrame f;
  EXPECT_EQ(can_.receive(f, 100'000'000).code, Errc::kMalformed);
  EXPECT_EQ(can_.receive(f, 100'000'000).code, Errc::kMalformed);
  EXPECT_EQ(can_.receive(f, 100'000'000).code, Errc::kMalformed);
  EXPECT_EQ(can_.counters().malformed, 3u);
  ::close(peer_);
  peer_ = -1;
  EXPECT_EQ(can_.receive(f, 100'000'000).code, Errc::kClosed);
}

TEST_F(HalLinuxSocketCanPair, SendAndReceiveDoNotAllocate) {
  peer_send(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING));
  peer_send(data_frame(0x42, false, 8));
  const CanFrame out = data_frame(0x43, false, 8);
  CanFrame in;
  executive::AllocationScope scope;
  const Status r = can_.receive(in, 100'000'000);
  const Status s = can_.send(out, 10'000'000);
  const Status t = can_.receive(in, 0);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(t.code, Errc::kTimeout);
}

TEST_F(HalLinuxSocketCanPair, FullQueueTimesOut) {
  // Nobody reads the peer: the socket buffer fills and POLLOUT never comes.
  const CanFrame f = data_frame(0x10, false, 8);
  Status s;
  int sent = 0;
  while ((s = can_.send(f, 0)).ok() && sent < 1'000'000) ++sent;
  ASSERT_EQ(s.code, Errc::kTimeout);
  EXPECT_GT(sent, 0);
  const std::int64_t t0 = monotonic_now_ns();
  EXPECT_EQ(can_.send(f, 3'000'000).code, Errc::kTimeout);
  const std::int64_t waited = monotonic_now_ns() - t0;
  EXPECT_GE(waited, 3'000'000);
  EXPECT_LT(waited, 200'000'000);
  EXPECT_EQ(can_.counters().frames_sent, static_cast<std::uint64_t>(sent));
}

/// A received message carrying an SO_RXQ_OVFL datum with `cumulative`.
struct OverflowMessage {
  explicit OverflowMessage(std::uint32_t cumulative) {
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    cmsghdr* c = CMSG_FIRSTHDR(&msg);
    c->cmsg_level = SOL_SOCKET;
    c->cmsg_type = SO_RXQ_OVFL;
    c->cmsg_len = CMSG_LEN(sizeof cumulative);
    std::memcpy(CMSG_DATA(c), &cumulative, sizeof cumulative);
  }
  alignas(cmsghdr) std::uint8_t control[CMSG_SPACE(sizeof(std::uint32_t))] = {};
  msghdr msg{};
};

TEST(HalLinuxSocketCan, RxQueueOverflowCountsIncrementsAcrossTheWrap) {
  RxQueueOverflow ovfl;
  EXPECT_EQ(ovfl.update(OverflowMessage(0).msg), 0u);
  EXPECT_EQ(ovfl.update(OverflowMessage(5).msg), 5u);
  EXPECT_EQ(ovfl.update(OverflowMessage(5).msg), 0u);
  EXPECT_EQ(ovfl.update(msghdr{}), 0u) << "no datum: nothing dropped";
  EXPECT_EQ(ovfl.update(OverflowMessage(0xFFFF'FFFEu).msg), 0xFFFF'FFF9u);
  EXPECT_EQ(ovfl.update(OverflowMessage(2).msg), 4u);
  EXPECT_EQ(ovfl.total(), std::uint64_t{5} + 0xFFFF'FFF9u + 4u);
}

TEST(HalLinuxSocketCan, MissingInterfaceSaysHowToBringItUp) {
  SocketCan can;
  const Status s = can.open("navboxcan9");
  EXPECT_EQ(s.code, Errc::kNotFound);
  EXPECT_NE(std::string_view(s.what).find("ip link set can0 up type can bitrate 1000000"),
            std::string_view::npos);
  EXPECT_EQ(can.open("an-interface-name-too-long").code, Errc::kInvalidArgument);
  CanFrame f;
  EXPECT_EQ(can.receive(f, 0).code, Errc::kClosed);
  EXPECT_EQ(can.send(f, 0).code, Errc::kClosed);
}

TEST(HalLinuxSocketCan, NonCanInterfaceIsRefused) {
  SocketCan can;
  const Status s = can.open("lo");
  // Without CAN in the kernel the socket is refused; with CAN, bind to lo is.
  EXPECT_TRUE(s.code == Errc::kUnsupported || s.code == Errc::kInvalidArgument)
      << describe(s.code) << ": " << s.what;
}

}  // namespace
}  // namespace navbox::hal::linux_port
