// Live UDP multicast on loopback: datagrams sent to a group through
// 127.0.0.1 (IP_MULTICAST_IF) come back to a receiver that joined the group
// on "lo" (no root, no route added); the sender's datagrams to a group out
// of "lo" and to a unicast address; and the endpoint syntax.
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
  const auto no_interface =
      UdpMulticastReceiver::open(*parse_udp_endpoint("239.255.48.4:8600@no-such-if0"));
  ASSERT_FALSE(no_interface.ok());
  EXPECT_NE(no_interface.error().find("no-such-if0"), std::string::npos);
}

}  // namespace
