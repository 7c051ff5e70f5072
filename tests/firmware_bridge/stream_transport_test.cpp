// MAVLink byte-stream transports on this machine: a UART through a pty pair (termios raw
// 8N1 at the configured baud, whole frames only, hang-up counted) and UDP on 127.0.0.1
// (peer learnt from the first datagram or fixed, foreign datagrams refused and counted).
// The kernel here has no AF_CAN; none of this needs it.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "stream_pair.hpp"

namespace snbv {
namespace {

using testing::ByteSink;

const TimePoint kT0{std::chrono::seconds(100)};

std::vector<std::uint8_t> heartbeatFrame(mavlink::Sender& tx, std::uint32_t custom_mode = 0) {
  mavlink::Heartbeat hb;
  hb.custom_mode = custom_mode;
  std::vector<std::uint8_t> buf(mavlink::kMaxFrame);
  buf.resize(tx.write(hb, buf.data(), buf.size()));
  return buf;
}

std::size_t framesIn(const std::string& bytes, mavlink::ParserStats& stats) {
  mavlink::Parser p;
  std::size_t n = 0;
  mavlink::Frame f;
  for (std::size_t pos = 0; pos < bytes.size();
       pos += 256) {  // the parser holds 1 KiB: feed it as a reader would
    p.push(reinterpret_cast<const std::uint8_t*>(bytes.data()) + pos,
           std::min<std::size_t>(256, bytes.size() - pos));
    while (p.poll(f)) ++n;
  }
  stats = p.stats();
  return n;
}

TEST(Serial, OpensAPtyRaw8N1AtTheConfiguredBaud) {
  testing::PtyPair pty;
  ASSERT_TRUE(pty.ok());
  SerialOptions o;
  o.device = pty.slave_path;
  o.baud = 921600;
  SerialTransport serial(o);
  ASSERT_TRUE(serial.open().isOk());
  const int fd = ::open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  termios t{};
  ASSERT_EQ(::tcgetattr(fd, &t), 0);
  ::close(fd);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG), 0u);  // raw: no line discipline, no echo
  EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);  // no parity, one stop bit, no flow control
  EXPECT_EQ(t.c_oflag & OPOST, 0u);                        // bytes leave as they are (no CR/LF mapping)
  EXPECT_EQ(::cfgetospeed(&t), static_cast<speed_t>(B921600));
  EXPECT_EQ(::cfgetispeed(&t), static_cast<speed_t>(B921600));
}

TEST(Serial, UnsupportedBaudAndMissingDeviceAreClearErrors) {
  EXPECT_FALSE(SerialTransport::supportedBaud(100000));
  EXPECT_TRUE(SerialTransport::supportedBaud(57600));
  SerialOptions o;
  o.device = "/dev/null";
  o.baud = 12345;
  SerialTransport bad_baud(o);
  EXPECT_EQ(bad_baud.open().code(), StatusCode::kInvalidArgument);
  o.device = "/nonexistent/ttyS9";
  o.baud = 57600;
  SerialTransport missing(o);
  const Status s = missing.open();
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("No such file"), std::string_view::npos) << s.message();
  EXPECT_EQ(missing.sendFrame(reinterpret_cast<const std::uint8_t*>("x"), 1).code(), StatusCode::kIoError);
}

TEST(Serial, FramesGoBothWaysByteExact) {
  testing::SerialPair pair;
  ASSERT_TRUE(pair.opened);
  mavlink::Sender tx(1, 191);
  std::string sent;
  for (int i = 0; i < 5; ++i) {
    const auto f = heartbeatFrame(tx, static_cast<std::uint32_t>(i));
    ASSERT_TRUE(pair.companion->sendFrame(f.data(), f.size()).isOk());
    sent.append(f.begin(), f.end());
  }
  ByteSink at_autopilot;
  testing::pollFor(*pair.autopilot, at_autopilot, sent.size(), kT0);
  EXPECT_EQ(at_autopilot.data, sent);
  mavlink::Sender ap_tx(1, 1);
  const auto back = heartbeatFrame(ap_tx, 4);
  ASSERT_TRUE(pair.autopilot->sendFrame(back.data(), back.size()).isOk());
  ByteSink at_companion;
  testing::pollFor(*pair.companion, at_companion, back.size(), kT0);
  EXPECT_EQ(at_companion.data, std::string(back.begin(), back.end()));
  EXPECT_EQ(pair.companion->stats().tx_frames, 5u);
  EXPECT_EQ(pair.companion->stats().rx_bytes, back.size());
}

// A frame that does not fit the output ring is dropped whole: what reaches the wire is
// whole frames only (a torn frame would cost the autopilot's parser the next one too).
TEST(Serial, AFrameThatDoesNotFitIsDroppedWholeAndCounted) {
  testing::PtyPair pty;
  ASSERT_TRUE(pty.ok());
  SerialOptions o;
  o.device = pty.slave_path;
  o.baud = 115200;
  o.tx_buffer_bytes = 512;
  SerialTransport serial(o);
  ASSERT_TRUE(serial.open().isOk());
  mavlink::Sender tx(1, 191);
  std::uint64_t refused = 0;
  for (int i = 0; i < 20000 && refused < 10; ++i) {  // nobody reads the master: the kernel fills up
    const auto f = heartbeatFrame(tx, static_cast<std::uint32_t>(i));
    if (serial.sendFrame(f.data(), f.size()).code() == StatusCode::kResourceExhausted) ++refused;
  }
  EXPECT_EQ(refused, 10u);
  EXPECT_EQ(serial.stats().tx_dropped, refused);
  EXPECT_LE(serial.stats().tx_high_water, 512u);
  // Drain the master while the transport writes out its ring (the pty hands bytes over
  // asynchronously: wait for them with poll(2), bounded).
  std::string wire;
  char buf[4096];
  for (int i = 0; i < 2000 && wire.size() < serial.stats().tx_bytes + serial.queued(); ++i) {
    ByteSink none;
    serial.poll(none, kT0);
    pollfd pfd{pty.master, POLLIN, 0};
    if (::poll(&pfd, 1, 100) <= 0) continue;
    const ssize_t n = ::read(pty.master, buf, sizeof buf);
    if (n > 0) wire.append(buf, static_cast<std::size_t>(n));
  }
  mavlink::ParserStats ps;
  const std::size_t frames = framesIn(wire, ps);
  EXPECT_EQ(frames, serial.stats().tx_frames);
  EXPECT_EQ(ps.garbage_bytes, 0u);
  EXPECT_EQ(ps.bad_crc, 0u);
  EXPECT_EQ(wire.size(), serial.stats().tx_bytes);
}

TEST(Serial, TheOtherEndClosingIsCountedNotFatal) {
  testing::PtyPair pty;
  ASSERT_TRUE(pty.ok());
  SerialOptions o;
  o.device = pty.slave_path;
  o.baud = 115200;
  SerialTransport serial(o);
  ASSERT_TRUE(serial.open().isOk());
  ::close(pty.master);
  pty.master = -1;
  ByteSink sink;
  serial.poll(sink, kT0);
  EXPECT_GE(serial.serialStats().hangups, 1u);
  EXPECT_GE(serial.stats().rx_errors, 1u);
  serial.poll(sink, kT0 + std::chrono::seconds(2));  // reopening a slave without master fails quietly
  EXPECT_EQ(sink.calls, 0u);
}

TEST(Udp, EndpointsParseStrictly) {
  std::uint32_t a = 0;
  std::uint16_t p = 0;
  ASSERT_TRUE(parseUdpEndpoint("127.0.0.1:14540", a, p));
  EXPECT_EQ(a, 0x7F000001u);
  EXPECT_EQ(p, 14540);
  EXPECT_TRUE(parseUdpEndpoint("0.0.0.0:0", a, p, true));
  for (const char* bad :
       {"127.0.0.1", "127.0.0.1:", ":14540", "127.0.0.1:0", "127.0.0.1:65536", "localhost:14540",
        "1.2.3:14540", "127.0.0.1:14540x", "300.0.0.1:1", "[::1]:14540"}) {
    EXPECT_FALSE(parseUdpEndpoint(bad, a, p)) << bad;
  }
}

TEST(Udp, LearnsThePeerFromItsFirstDatagramAndAnswersIt) {
  testing::UdpPair pair;
  ASSERT_TRUE(pair.opened);
  mavlink::Sender tx(1, 191);
  const auto f = heartbeatFrame(tx);
  // Nobody to send to yet: dropped and counted, never sent to a guessed address.
  EXPECT_EQ(pair.companion->sendFrame(f.data(), f.size()).code(), StatusCode::kUnavailable);
  EXPECT_EQ(pair.companion->udpStats().tx_no_peer, 1u);
  EXPECT_EQ(pair.companion->stats().tx_dropped, 1u);
  mavlink::Sender ap_tx(1, 1);
  const auto hb = heartbeatFrame(ap_tx, 7);
  ASSERT_TRUE(pair.autopilot->sendFrame(hb.data(), hb.size()).isOk());
  ByteSink at_companion;
  pair.companion->poll(at_companion, kT0);
  EXPECT_EQ(at_companion.data, std::string(hb.begin(), hb.end()));
  EXPECT_TRUE(pair.companion->hasPeer());
  EXPECT_EQ(pair.companion->udpStats().peers_learnt, 1u);
  ASSERT_TRUE(pair.companion->sendFrame(f.data(), f.size()).isOk());
  ByteSink at_autopilot;
  pair.autopilot->poll(at_autopilot, kT0);
  EXPECT_EQ(at_autopilot.data, std::string(f.begin(), f.end()));
}

TEST(Udp, DatagramsFromAnotherAddressAreRefusedAndCounted) {
  testing::UdpPair pair;
  ASSERT_TRUE(pair.opened);
  mavlink::Sender ap_tx(1, 1);
  const auto hb = heartbeatFrame(ap_tx);
  ASSERT_TRUE(pair.autopilot->sendFrame(hb.data(), hb.size()).isOk());
  ByteSink sink;
  pair.companion->poll(sink, kT0);
  ASSERT_TRUE(pair.companion->hasPeer());
  // A stranger on the loopback sends a valid frame to the companion's port.
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(0x7F000001u);
  to.sin_port = htons(pair.companion->localPort());
  ASSERT_EQ(::sendto(s, hb.data(), hb.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(hb.size()));
  ::close(s);
  const std::size_t before = sink.data.size();
  pair.companion->poll(sink, kT0 + std::chrono::milliseconds(10));
  EXPECT_EQ(sink.data.size(), before);
  EXPECT_EQ(pair.companion->udpStats().datagrams_foreign, 1u);
  EXPECT_EQ(pair.companion->stats().rx_rejected, 1u);
}

TEST(Udp, ALearntPeerSilentForItsTimeoutIsLearntAgain) {
  testing::UdpPair pair;
  ASSERT_TRUE(pair.opened);
  mavlink::Sender ap_tx(1, 1);
  const auto hb = heartbeatFrame(ap_tx);
  ASSERT_TRUE(pair.autopilot->sendFrame(hb.data(), hb.size()).isOk());
  ByteSink sink;
  pair.companion->poll(sink, kT0);
  // The autopilot restarts on another port (a SITL restarted, a router reconnecting).
  UdpOptions o;
  o.bind = "127.0.0.1:0";
  o.remote = "127.0.0.1:" + std::to_string(pair.companion->localPort());
  UdpTransport restarted(o);
  ASSERT_TRUE(restarted.open().isOk());
  ASSERT_TRUE(restarted.sendFrame(hb.data(), hb.size()).isOk());
  pair.companion->poll(sink, kT0 + std::chrono::seconds(1));  // within 3 s: a stranger
  EXPECT_EQ(pair.companion->udpStats().datagrams_foreign, 1u);
  ASSERT_TRUE(restarted.sendFrame(hb.data(), hb.size()).isOk());
  pair.companion->poll(sink, kT0 + std::chrono::seconds(4));  // the old peer silent for 4 s: learnt again
  EXPECT_EQ(pair.companion->udpStats().peers_learnt, 2u);
  mavlink::Sender tx(1, 191);
  const auto f = heartbeatFrame(tx);
  ASSERT_TRUE(pair.companion->sendFrame(f.data(), f.size()).isOk());
  ByteSink at_restarted;
  restarted.poll(at_restarted, kT0 + std::chrono::seconds(4));
  EXPECT_EQ(at_restarted.data.size(), f.size());
}

TEST(LinkConfigSchema, StreamTransportsAndTheAutopilotProfileAreValidated) {
  const auto& schema = linkSchema();
  auto serial =
      config::loadText("transport: serial\nautopilot: px4\nserial:\n  device: /dev/ttyTHS1\n  baud: 921600\n",
                       "link.yaml", schema);
  ASSERT_TRUE(serial) << serial.error().message();
  EXPECT_EQ(serial->transport, LinkTransportKind::kSerial);
  EXPECT_EQ(serial->autopilot, AutopilotKind::kPx4);
  EXPECT_EQ(serial->serial.baud, 921600);
  auto udp = config::loadText("transport: udp\nudp:\n  bind: 0.0.0.0:14540\n  remote: 192.168.1.10:14580\n",
                              "link.yaml", schema);
  ASSERT_TRUE(udp) << udp.error().message();
  EXPECT_EQ(udp->udp.remote, "192.168.1.10:14580");
  EXPECT_EQ(udp->autopilot, AutopilotKind::kArduPilot);
  struct Bad {
    const char* yaml;
    const char* key;
  };
  for (const Bad& b : std::initializer_list<Bad>{
           {"transport: serial\nserial:\n  baud: 100000\n", "baud"},  // not a termios baud
           {"transport: serial\nserial:\n  baud: 4800\n", "baud"},
           {"transport: serial\nserial:\n  device: ''\n", "device"},
           {"transport: udp\nudp:\n  bind: localhost:14540\n", "bind"},
           {"transport: udp\nudp:\n  remote: 10.0.0.1\n", "remote"},
           {"transport: udp\nudp:\n  peer_timeout_s: 0\n", "peer_timeout_s"},
           {"transport: udp\nautopilot: inav\n", "autopilot"},
           {"transport: socketcan\nautopilot: px4\n", "autopilot"},  // PX4 takes no setpoints over DroneCAN
           {"transport: tcp\n", "transport"},
       }) {
    auto r = config::loadText(b.yaml, "link.yaml", schema);
    ASSERT_FALSE(r) << b.yaml;
    EXPECT_NE(r.error().message().find(b.key), std::string::npos) << b.yaml << " -> " << r.error().message();
  }
}

}  // namespace
}  // namespace snbv
