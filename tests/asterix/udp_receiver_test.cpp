// Live UDP multicast on loopback: datagrams sent to a group through
// 127.0.0.1 (IP_MULTICAST_IF) come back to a receiver that joined the group
// on "lo" (no root, no route added); the sender's datagrams to a group out
// of "lo" and to a unicast address; several groups and ports in one
// receiver; source filters (source-specific multicast, and unicast senders
// dropped and counted) with senders bound to 127.0.0.1 and 127.0.0.2; and
// the endpoint syntax.
#include "radbias/asterix/udp_receiver.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "loopback_sender.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"

namespace {

using namespace radbias::asterix;

using radbias::testing::LoopbackSender;

std::uint16_t test_port() {
  // Spread over runs so that a lingering socket of another run does not matter.
  return static_cast<std::uint16_t>(20000 + (::getpid() % 20000));
}

std::vector<std::uint8_t> datagram_of(int n) {
  Cat048Report r;
  r.source = DataSource{1, 2};
  r.time_of_day_s = 100.0 + n;
  r.position = MeasuredPolar{10.0 + n, 45.0};
  std::vector<std::vector<std::uint8_t>> records{encode_cat048_record(r), encode_cat048_record(r)};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(48, records, bytes);
  return bytes;
}

TEST(AsterixUdp, ReceivesMulticastOnLoopback) {
  const std::uint16_t port = test_port();
  const auto endpoint = parse_udp_endpoint("239.255.48.1:" + std::to_string(port) + "@lo");
  ASSERT_TRUE(endpoint.ok()) << endpoint.error();
  auto receiver = UdpMulticastReceiver::open(*endpoint);
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  // Another group on the same port is not ours.
  auto other = UdpMulticastReceiver::open(
      *parse_udp_endpoint("239.255.48.2:" + std::to_string(port) + "@127.0.0.1"));
  ASSERT_TRUE(other.ok()) << other.error();

  LoopbackSender sender;
  ASSERT_TRUE(sender.ok());
  DecodedRecords records;
  DecodeCounters counters;
  int datagrams = 0;
  for (int n = 0; n < 5; ++n) {
    ASSERT_TRUE(sender.send("239.255.48.1", port, datagram_of(n)));
    const auto got = (*receiver)->receive(2000);
    ASSERT_TRUE(got.ok()) << got.error();
    ASSERT_TRUE(got->has_value()) << "no datagram within 2 s";
    ++datagrams;
    decode_blocks((*got)->payload, (*got)->arrival_utc_s, records, counters);
  }
  EXPECT_EQ(datagrams, 5);
  ASSERT_EQ(records.cat048.size(), 10u);
  EXPECT_EQ(records.cat048[9].position->rho_nm, 14.0);
  // Nothing reached the receiver of the other group.
  const auto none = (*other)->receive(0);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
}

TEST(AsterixUdp, SenderReachesAGroupOutOfAnInterfaceAndAUnicastAddress) {
  const auto port = static_cast<std::uint16_t>(test_port() + 1);
  for (const std::string address : {"239.255.48.5", "127.0.0.1"}) {
    SCOPED_TRACE(address);
    const std::string at = address + ":" + std::to_string(port);
    auto receiver = UdpMulticastReceiver::open(*parse_udp_endpoint(at + "@lo"));
    ASSERT_TRUE(receiver.ok()) << receiver.error();
    auto sender = UdpSender::open(*parse_udp_endpoint(at + "@lo"));
    ASSERT_TRUE(sender.ok()) << sender.error();
    for (int n = 0; n < 3; ++n) {
      ASSERT_TRUE((*sender)->send(datagram_of(n)).ok());
      const auto got = (*receiver)->receive(2000);
      ASSERT_TRUE(got.ok()) << got.error();
      ASSERT_TRUE(got->has_value()) << "no datagram within 2 s";
      EXPECT_EQ((*got)->payload, datagram_of(n));
    }
  }
  // A unicast peer that does not listen is not a failure of the sender.
  auto nobody = UdpSender::open(*parse_udp_endpoint("127.0.0.1:" + std::to_string(port)));
  ASSERT_TRUE(nobody.ok()) << nobody.error();
  for (int n = 0; n < 3; ++n) EXPECT_TRUE((*nobody)->send(datagram_of(n)).ok());
  const auto no_interface = UdpSender::open(*parse_udp_endpoint("239.255.48.5:8600@no-such-if0"));
  ASSERT_FALSE(no_interface.ok());
  EXPECT_NE(no_interface.error().find("no-such-if0"), std::string::npos);
}

// Datagrams until `timeout_ms` passes without one, by endpoint index.
std::vector<std::vector<std::vector<std::uint8_t>>> drain(UdpMulticastReceiver& receiver,
                                                          int timeout_ms) {
  std::vector<std::vector<std::vector<std::uint8_t>>> by_endpoint(receiver.endpoints().size());
  for (;;) {
    auto got = receiver.receive(timeout_ms);
    EXPECT_TRUE(got.ok()) << got.error();
    if (!got.ok() || !got->has_value()) return by_endpoint;
    by_endpoint.at((*got)->endpoint_index).push_back((*got)->payload);
  }
}

// One receiver, one thread: three groups on one port, a fourth on another
// port and a unicast port; each datagram comes back once, on its endpoint.
TEST(AsterixUdp, OneReceiverTakesManyGroupsAndPorts) {
  const auto port = static_cast<std::uint16_t>(test_port() + 2);
  const auto other_port = static_cast<std::uint16_t>(test_port() + 3);
  const std::vector<std::string> texts = {"239.255.48.11:" + std::to_string(port) + "@lo",
                                          "239.255.48.12:" + std::to_string(port) + "@lo",
                                          "239.255.48.13:" + std::to_string(port) + "@127.0.0.1",
                                          "239.255.48.11:" + std::to_string(other_port) + "@lo",
                                          "127.0.0.1:" + std::to_string(other_port)};
  std::vector<UdpEndpoint> endpoints;
  endpoints.reserve(texts.size());
  for (const std::string& text : texts) endpoints.push_back(*parse_udp_endpoint(text));
  auto receiver = UdpMulticastReceiver::open(endpoints);
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  LoopbackSender sender;
  ASSERT_TRUE(sender.ok());
  // Endpoint k gets k + 1 datagrams, numbered 10 k + j.
  for (std::size_t k = 0; k < endpoints.size(); ++k) {
    for (std::size_t j = 0; j <= k; ++j) {
      ASSERT_TRUE(sender.send(endpoints[k].group, endpoints[k].port,
                              datagram_of(static_cast<int>(10 * k + j))));
    }
  }
  const auto got = drain(**receiver, 300);
  for (std::size_t k = 0; k < endpoints.size(); ++k) {
    SCOPED_TRACE(texts[k]);
    ASSERT_EQ(got[k].size(), k + 1);
    for (std::size_t j = 0; j <= k; ++j) {
      EXPECT_EQ(got[k][j], datagram_of(static_cast<int>(10 * k + j)));
    }
    EXPECT_EQ((*receiver)->received(k), k + 1);
    EXPECT_EQ((*receiver)->from_other_source(k), 0u);
  }
}

// Datagrams waiting on several sockets come out in their order of arrival,
// not by turns: a busy group and a sparse one, all sent before any is read.
TEST(AsterixUdp, ManyGroupsComeOutInTheirOrderOfArrival) {
  const auto port = static_cast<std::uint16_t>(test_port() + 6);
  const std::vector<std::string> groups = {"239.255.48.15", "239.255.48.16", "239.255.48.17"};
  std::vector<UdpEndpoint> endpoints;
  endpoints.reserve(groups.size());
  for (const std::string& group : groups) {
    endpoints.push_back(*parse_udp_endpoint(group + ":" + std::to_string(port) + "@lo"));
  }
  auto receiver = UdpMulticastReceiver::open(endpoints);
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  LoopbackSender sender;
  ASSERT_TRUE(sender.ok());
  // Group 0 every datagram but each fifth (group 1) and each seventh (group 2).
  std::vector<std::size_t> sent_to;
  for (int n = 0; n < 60; ++n) {
    const std::size_t group = n % 7 == 6 ? 2 : n % 5 == 4 ? 1 : 0;
    ASSERT_TRUE(sender.send(groups[group], port, datagram_of(n)));
    sent_to.push_back(group);
  }
  double previous_s = 0.0;
  for (int n = 0; n < 60; ++n) {
    const auto got = (*receiver)->receive(1000);
    ASSERT_TRUE(got.ok()) << got.error();
    ASSERT_TRUE(got->has_value()) << "datagram " << n << " missing";
    EXPECT_EQ((*got)->payload, datagram_of(n)) << "datagram " << n;
    EXPECT_EQ((*got)->endpoint_index, sent_to[n]) << "datagram " << n;
    EXPECT_GE((*got)->arrival_utc_s, previous_s);
    previous_s = (*got)->arrival_utc_s;
  }
  // Dated by the kernel on arrival, within a few seconds of now.
  const double now_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(previous_s, now_s, 5.0);
}

// A group joined for one source (IP_ADD_SOURCE_MEMBERSHIP) takes that
// sender's datagrams only; an unfiltered receiver of the same group shows
// that the other sender's did reach the host.
TEST(AsterixUdp, ASourceFilteredGroupTakesItsSourceOnly) {
  const auto port = static_cast<std::uint16_t>(test_port() + 4);
  const std::string group = "239.255.48.14";
  LoopbackSender first("127.0.0.1");
  LoopbackSender second("127.0.0.2");
  ASSERT_TRUE(first.ok() && second.ok()) << "cannot bind senders to 127.0.0.1 and 127.0.0.2";
  auto filtered = UdpMulticastReceiver::open(
      *parse_udp_endpoint(group + ":" + std::to_string(port) + "@lo/from=127.0.0.2"));
  ASSERT_TRUE(filtered.ok()) << filtered.error();
  auto everything =
      UdpMulticastReceiver::open(*parse_udp_endpoint(group + ":" + std::to_string(port) + "@lo"));
  ASSERT_TRUE(everything.ok()) << everything.error();
  for (int n = 0; n < 4; ++n) {
    ASSERT_TRUE(first.send(group, port, datagram_of(100 + n)));
    ASSERT_TRUE(second.send(group, port, datagram_of(200 + n)));
  }
  const auto taken = drain(**filtered, 300);
  ASSERT_EQ(taken[0].size(), 4u);
  for (int n = 0; n < 4; ++n) EXPECT_EQ(taken[0][n], datagram_of(200 + n));
  EXPECT_EQ(drain(**everything, 100)[0].size(), 8u);
}

// Unicast: a source filter drops the other senders' datagrams and counts them.
TEST(AsterixUdp, AUnicastSourceFilterDropsAndCountsOtherSenders) {
  const auto port = static_cast<std::uint16_t>(test_port() + 5);
  auto receiver = UdpMulticastReceiver::open(
      *parse_udp_endpoint("127.0.0.1:" + std::to_string(port) + "/from=127.0.0.2"));
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  LoopbackSender first("127.0.0.1");
  LoopbackSender second("127.0.0.2");
  ASSERT_TRUE(first.ok() && second.ok()) << "cannot bind senders to 127.0.0.1 and 127.0.0.2";
  for (int n = 0; n < 3; ++n) {
    ASSERT_TRUE(first.send("127.0.0.1", port, datagram_of(100 + n)));
    ASSERT_TRUE(second.send("127.0.0.1", port, datagram_of(200 + n)));
  }
  const auto taken = drain(**receiver, 300);
  ASSERT_EQ(taken[0].size(), 3u);
  for (int n = 0; n < 3; ++n) EXPECT_EQ(taken[0][n], datagram_of(200 + n));
  EXPECT_EQ((*receiver)->received(0), 3u);
  EXPECT_EQ((*receiver)->from_other_source(0), 3u);
}

TEST(AsterixUdp, ReceiveTimesOutSoThatACallerCanStop) {
  auto receiver = UdpMulticastReceiver::open(
      *parse_udp_endpoint("239.255.48.3:" + std::to_string(test_port()) + "@lo"));
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  const auto start = std::chrono::steady_clock::now();
  const auto got = (*receiver)->receive(200);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(got.ok());
  EXPECT_FALSE(got->has_value());
  EXPECT_GE(waited_s, 0.15);
  EXPECT_LT(waited_s, 2.0);
}

TEST(AsterixUdp, EndpointSyntax) {
  const auto plain = parse_udp_endpoint("232.1.1.31:21131");
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->group, "232.1.1.31");
  EXPECT_EQ(plain->port, 21131);
  EXPECT_TRUE(plain->interface_name.empty());
  EXPECT_EQ(parse_udp_endpoint("232.1.1.31:21131@eth0")->interface_name, "eth0");
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31").ok());
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31:0").ok());
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31:70000").ok());
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31:80x").ok());
  EXPECT_FALSE(parse_udp_endpoint("radar.local:8600").ok());
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31:8600@").ok());
  const auto filtered = parse_udp_endpoint("232.1.1.31:21131@eth1/from=10.1.2.3");
  ASSERT_TRUE(filtered.ok()) << filtered.error();
  EXPECT_EQ(filtered->group, "232.1.1.31");
  EXPECT_EQ(filtered->interface_name, "eth1");
  EXPECT_EQ(filtered->source, "10.1.2.3");
  EXPECT_EQ(to_string(*filtered), "232.1.1.31:21131@eth1/from=10.1.2.3");
  EXPECT_EQ(parse_udp_endpoint("232.1.1.31:21131/from=10.1.2.3")->source, "10.1.2.3");
  EXPECT_EQ(to_string(*plain), "232.1.1.31:21131");
  const auto bad_source = parse_udp_endpoint("232.1.1.31:21131/from=radar-7");
  ASSERT_FALSE(bad_source.ok());
  EXPECT_NE(bad_source.error().find("source 'radar-7' is not an IPv4 address"), std::string::npos)
      << bad_source.error();
  const auto bad_filter = parse_udp_endpoint("232.1.1.31:21131/source=10.1.2.3");
  ASSERT_FALSE(bad_filter.ok());
  EXPECT_NE(bad_filter.error().find("expected /from=SOURCE"), std::string::npos)
      << bad_filter.error();
  EXPECT_FALSE(parse_udp_endpoint("232.1.1.31:21131/from=").ok());
  // A source filters what is received: a destination refuses it.
  const auto sender = UdpSender::open(*filtered);
  ASSERT_FALSE(sender.ok());
  EXPECT_NE(sender.error().find("a destination takes none"), std::string::npos) << sender.error();
  // An endpoint given twice would bring every datagram twice.
  const auto twice = UdpMulticastReceiver::open(std::vector<UdpEndpoint>{
      *parse_udp_endpoint("239.255.48.9:8600@lo"), *parse_udp_endpoint("239.255.48.9:8600@lo")});
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().find("239.255.48.9:8600@lo: given twice"), std::string::npos)
      << twice.error();
  const auto no_interface =
      UdpMulticastReceiver::open(*parse_udp_endpoint("239.255.48.4:8600@no-such-if0"));
  ASSERT_FALSE(no_interface.ok());
  EXPECT_NE(no_interface.error().find("no-such-if0"), std::string::npos);
}

}  // namespace
