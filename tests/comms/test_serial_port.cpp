#include <doctest/doctest.h>

#include <termios.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "comms/maestro.hpp"
#include "comms/serial_port.hpp"
#include "tests/comms/maestro_decoder.hpp"
#include "tests/comms/pty_peer.hpp"

using aw::comms::LinkState;
using aw::comms::SerialConfig;
using aw::comms::SerialPort;
using aw::comms::WriteResult;
using aw::test::PtyPeer;
using namespace std::chrono_literals;

namespace {

SerialConfig config_for(const std::string& device) {
  SerialConfig c;
  c.device = device;
  c.write_wait = 5ms;
  c.reconnect_first = 100ms;
  c.reconnect_max = 400ms;
  return c;
}

// A Set Multiple Targets frame whose data bytes are the characters a cooked terminal would
// translate or swallow: LF, CR, XON (0x11), XOFF (0x13), DEL (0x7F), ^C (0x03).
const std::vector<std::uint8_t> control_character_frame{
    0x9F, 0x06, 0x00, 0x0A, 0x0D, 0x11, 0x13, 0x7F, 0x03, 0x0D, 0x0A, 0x03, 0x7F, 0x13, 0x11};

aw::comms::maestro::Frame encode_control_character_frame() {
  using aw::comms::maestro::Target;
  // low + 128 * high for each pair above.
  const std::array<Target, 6> targets{
      Target::quarter_us(10 + 128 * 13), Target::quarter_us(17 + 128 * 19),
      Target::quarter_us(127 + 128 * 3), Target::quarter_us(13 + 128 * 10),
      Target::quarter_us(3 + 128 * 127), Target::quarter_us(19 + 128 * 17)};
  return aw::comms::maestro::set_multiple_targets(0, targets);
}

termios line_settings(const PtyPeer& peer) {
  termios tio{};
  REQUIRE(::tcgetattr(peer.master(), &tio) == 0);
  return tio;
}

}  // namespace

TEST_CASE("the port turns a cooked terminal into a raw 8N1 line") {
  PtyPeer peer;
  // A fresh pty is cooked: echo, canonical input, output post-processing. The port must
  // change all of that, so the checks below cannot pass by default.
  const termios before = line_settings(peer);
  REQUIRE((before.c_lflag & ECHO) != 0);
  REQUIRE((before.c_oflag & OPOST) != 0);

  SerialConfig config = config_for(peer.slave_path());
  config.baud = 57600;
  SerialPort port(config);
  REQUIRE(port.state() == LinkState::connected);

  const termios tio = line_settings(peer);
  CHECK((tio.c_cflag & CSIZE) == CS8);
  CHECK((tio.c_cflag & CSTOPB) == 0);
  CHECK((tio.c_cflag & PARENB) == 0);
  CHECK((tio.c_cflag & CLOCAL) != 0);
  CHECK((tio.c_cflag & CREAD) != 0);
  CHECK((tio.c_oflag & OPOST) == 0);
  CHECK((tio.c_lflag & (ECHO | ICANON | ISIG | IEXTEN)) == 0);
  CHECK((tio.c_iflag & (IXON | IXOFF | ICRNL | INLCR | IGNCR | ISTRIP)) == 0);
  CHECK(::cfgetospeed(&tio) == B57600);
  CHECK(port.counters().connects == 1);
}

TEST_CASE("a pty peer receives exactly the frame's bytes, control characters included") {
  const auto frame = encode_control_character_frame();
  REQUIRE(std::vector<std::uint8_t>(frame.begin(), frame.end()) == control_character_frame);

  PtyPeer peer;
  SerialPort port(config_for(peer.slave_path()));
  REQUIRE(port.state() == LinkState::connected);
  CHECK(port.write_frame(frame.view()) == WriteResult::sent);
  const std::vector<std::uint8_t> received = peer.read_at_least(15);
  CHECK(received == control_character_frame);
  CHECK(port.counters().frames_sent == 1);
  CHECK(port.counters().frames_dropped == 0);
  const auto decoded = aw::test::decode_maestro(received);
  CHECK(decoded.errors.empty());
  CHECK(decoded.commands.size() == 1);
}

TEST_CASE("bytes from the peer arrive untranslated and are not echoed back") {
  PtyPeer peer;
  SerialPort port(config_for(peer.slave_path()));
  REQUIRE(port.state() == LinkState::connected);
  // CR, LF, XON, XOFF, ^C, DEL, ^D (EOF in canonical mode), ^Z, and a byte above 127.
  const std::vector<std::uint8_t> reply{0x0D, 0x0A, 0x11, 0x13, 0x03, 0x7F, 0x04, 0x1A, 0xFF};
  peer.write(reply);
  std::vector<std::uint8_t> got;
  std::array<std::uint8_t, 64> buf{};
  for (int i = 0; i < 60 && got.size() < reply.size(); ++i) {
    const std::size_t n = port.read(buf, 50ms);
    got.insert(got.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
  }
  CHECK(got == reply);
  CHECK(port.counters().bytes_received == reply.size());
  CHECK(peer.read_all().empty());  // no echo
}

TEST_CASE("a closed peer is detected, counted, and the port reconnects when one returns") {
  aw::test::DeviceLink link;
  PtyPeer first;
  link.point_at(first.slave_path());
  SerialPort port(config_for(link.path()));
  REQUIRE(port.state() == LinkState::connected);
  const auto frame = encode_control_character_frame();
  CHECK(port.write_frame(frame.view()) == WriteResult::sent);
  CHECK(first.read_at_least(15) == control_character_frame);

  first.close();  // the cable is pulled
  const auto lost_at = aw::comms::SteadyClock::now();
  port.service(lost_at);
  CHECK(port.state() == LinkState::reconnecting);
  CHECK(port.counters().disconnects == 1);

  // While the device is away, frames are dropped and counted, never queued.
  CHECK(port.write_frame(frame.view()) == WriteResult::dropped);
  CHECK(port.counters().frames_dropped == 1);

  // No device yet: an attempt fails and names the path.
  port.service(lost_at + 100ms);
  CHECK(port.state() == LinkState::reconnecting);
  CHECK(port.last_error().find(link.path()) != std::string::npos);

  PtyPeer second;
  link.point_at(second.slave_path());
  // The next attempt is due 2 x 100 ms after the failed one: not before.
  port.service(lost_at + 250ms);
  CHECK(port.state() == LinkState::reconnecting);
  port.service(lost_at + 300ms);
  REQUIRE(port.state() == LinkState::connected);
  CHECK(port.counters().connects == 2);

  CHECK(port.write_frame(frame.view()) == WriteResult::sent);
  CHECK(second.read_at_least(15) == control_character_frame);  // once, and only the new frame
  CHECK(port.counters().frames_sent == 2);
  CHECK(port.counters().frames_dropped == 1);
  CHECK(port.counters().disconnects == 1);
}

TEST_CASE("a write to a vanished device is a detected loss, not a silent one") {
  PtyPeer peer;
  SerialPort port(config_for(peer.slave_path()));
  REQUIRE(port.state() == LinkState::connected);
  peer.close();
  const auto frame = encode_control_character_frame();
  CHECK(port.write_frame(frame.view()) == WriteResult::dropped);
  CHECK(port.state() == LinkState::reconnecting);
  CHECK(port.counters().disconnects == 1);
  CHECK(port.counters().frames_dropped == 1);
  CHECK(port.counters().frames_sent == 0);
}

TEST_CASE("a read from a vanished device is a detected loss") {
  PtyPeer peer;
  SerialPort port(config_for(peer.slave_path()));
  REQUIRE(port.state() == LinkState::connected);
  peer.close();
  std::array<std::uint8_t, 16> buf{};
  CHECK(port.read(buf, 50ms) == 0);
  CHECK(port.state() == LinkState::reconnecting);
  CHECK(port.counters().disconnects == 1);
  CHECK(port.read(buf, 0ms) == 0);  // once lost, reading is a no-op, not an error
  CHECK(port.counters().disconnects == 1);
}

TEST_CASE("a peer that stops reading: frames are dropped and counted, none cut or doubled") {
  PtyPeer peer;
  SerialConfig config = config_for(peer.slave_path());
  config.write_wait = 1ms;
  SerialPort port(config);
  REQUIRE(port.state() == LinkState::connected);

  // Frame k carries target k on every channel, so the peer can tell frames apart.
  auto frame_for = [](std::uint16_t k) {
    using aw::comms::maestro::Target;
    const Target t = Target::quarter_us(k);
    const std::array<Target, 6> six{t, t, t, t, t, t};
    return aw::comms::maestro::set_multiple_targets(0, six);
  };
  std::uint16_t submitted = 0;
  while (port.counters().frames_dropped < 20 && submitted < 16000) {
    ++submitted;
    port.write_frame(frame_for(submitted).view());
  }
  REQUIRE(port.counters().frames_dropped >= 20);  // the pty's buffer did fill up
  CHECK(port.state() == LinkState::connected);    // a full buffer is not a lost device
  const auto& c = port.counters();
  CHECK(c.frames_sent + c.frames_dropped + (port.has_pending_tail() ? 1u : 0u) == submitted);

  // The peer reads again: the pending tail, if any, goes first, then later frames.
  std::vector<std::uint8_t> received;
  const auto give_up = aw::comms::SteadyClock::now() + 5s;
  while ((port.has_pending_tail() || received.size() < 15 * c.frames_sent) &&
         aw::comms::SteadyClock::now() < give_up) {
    const auto chunk = peer.read_all(5ms);
    received.insert(received.end(), chunk.begin(), chunk.end());
    port.service();
  }
  CHECK_FALSE(port.has_pending_tail());
  ++submitted;
  CHECK(port.write_frame(frame_for(submitted).view()) == WriteResult::sent);
  const auto last = peer.read_at_least(15);
  received.insert(received.end(), last.begin(), last.end());

  CHECK(c.frames_sent + c.frames_dropped == submitted);
  const auto decoded = aw::test::decode_maestro(received);
  CHECK(decoded.errors.empty());  // no frame was cut by another
  CHECK(decoded.commands.size() == c.frames_sent);
  int previous = 0;
  bool increasing = true;
  for (const auto& cmd : decoded.commands) {
    increasing = increasing && cmd.values.front() > previous;  // none twice, none reordered
    previous = cmd.values.front();
  }
  CHECK(increasing);
  CHECK(previous == submitted);
}

TEST_CASE("a peer that takes nothing costs one wait for room, not one a frame") {
  // With a wait of 300 ms a frame, 20 frames to a peer that reads nothing would take 6 s
  // if each waited; once the output has stayed full through one wait, none waits.
  PtyPeer peer;
  SerialConfig config = config_for(peer.slave_path());
  config.write_wait = 300ms;
  SerialPort port(config);
  REQUIRE(port.state() == LinkState::connected);
  const auto frame =
      aw::comms::maestro::set_target(0, aw::comms::maestro::Target::quarter_us(6000));
  int submitted = 0;
  while (!port.stalled() && submitted < 100000) {
    port.write_frame(frame.view());
    ++submitted;
  }
  REQUIRE(port.stalled());
  CHECK(port.counters().stalls == 1);
  CHECK(port.state() == LinkState::connected);
  const auto dropped = port.counters().frames_dropped;
  const auto start = aw::comms::SteadyClock::now();
  for (int i = 0; i < 20; ++i) CHECK(port.write_frame(frame.view()) == WriteResult::dropped);
  CHECK(aw::comms::SteadyClock::now() - start < 3s);  // 6 s if each had waited
  CHECK(port.counters().frames_dropped == dropped + 20);
  CHECK(port.counters().stalls == 1);
  // The peer reads again: service() sees the room (or finishes the tail), the stall ends,
  // and the next frame goes out.
  const auto give_up = aw::comms::SteadyClock::now() + 5s;
  while (port.stalled() && aw::comms::SteadyClock::now() < give_up) {
    peer.read_all(5ms);
    port.service();
  }
  CHECK_FALSE(port.stalled());
  CHECK(port.write_frame(frame.view()) == WriteResult::sent);
  CHECK(port.counters().stalls == 1);
}

TEST_CASE("reconnect back-off doubles from the first delay up to the ceiling") {
  using aw::comms::reconnect_delay;
  CHECK(reconnect_delay(0, 100ms, 2000ms) == 100ms);
  CHECK(reconnect_delay(1, 100ms, 2000ms) == 200ms);
  CHECK(reconnect_delay(4, 100ms, 2000ms) == 1600ms);
  CHECK(reconnect_delay(5, 100ms, 2000ms) == 2000ms);
  CHECK(reconnect_delay(1000, 100ms, 2000ms) == 2000ms);
}

TEST_CASE("a missing device starts the port reconnecting") {
  SerialPort port(config_for("/nonexistent/ttyACM0"));
  CHECK(port.state() == LinkState::reconnecting);
  CHECK(port.last_error().find("/nonexistent/ttyACM0") != std::string::npos);
  CHECK(port.write_frame(encode_control_character_frame().view()) == WriteResult::dropped);
}

TEST_CASE("bad serial settings and a device that is not a terminal are refused") {
  SerialConfig bad = config_for("/dev/null");
  bad.baud = 12345;
  CHECK_THROWS_AS(SerialPort{bad}, std::invalid_argument);
  CHECK_THROWS_AS(SerialPort{config_for("")}, std::invalid_argument);

  // A device that is not a terminal is refused at open, not driven blindly.
  SerialPort not_a_tty(config_for("/dev/null"));
  CHECK(not_a_tty.state() == LinkState::reconnecting);
}

TEST_CASE("close() is deliberate: disconnected, and no reconnect until open()") {
  PtyPeer peer;
  SerialPort port(config_for(peer.slave_path()));
  REQUIRE(port.state() == LinkState::connected);
  port.close();
  CHECK(port.state() == LinkState::disconnected);
  port.service(aw::comms::SteadyClock::now() + 10s);
  CHECK(port.state() == LinkState::disconnected);
  CHECK(port.counters().disconnects == 0);
  port.open();
  CHECK(port.state() == LinkState::connected);
  CHECK(port.counters().connects == 2);
}

TEST_CASE("a serial section reads into the port settings") {
  const auto c = aw::comms::read_serial_config(aw::YamlMap::load_string(
      "device: /dev/ttyACM0\nbaud: 9600\nwrite_wait_ms: 2\nreconnect_first_ms: 50\n"
      "reconnect_max_ms: 800\n",
      "hw.yaml"));
  CHECK(c.device == "/dev/ttyACM0");
  CHECK(c.baud == 9600);
  CHECK(c.write_wait == 2ms);
  CHECK(c.reconnect_first == 50ms);
  CHECK(c.reconnect_max == 800ms);

  auto error_of = [](const std::string& yaml) -> std::string {
    try {
      aw::comms::read_serial_config(aw::YamlMap::load_string(yaml, "hw.yaml"));
    } catch (const aw::YamlError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(error_of("baud: 9600\n").find("device: required key is missing") != std::string::npos);
  CHECK(error_of("device: /dev/ttyACM0\nbaud: 12345\n").find("hw.yaml:2: baud: not a standard") ==
        0);
  CHECK(error_of("device: /dev/ttyACM0\nreconnect_first_ms: 500\nreconnect_max_ms: 100\n")
            .find("hw.yaml:3: reconnect_max_ms") == 0);
  CHECK(error_of("device: /dev/ttyACM0\nbaud_rate: 9600\n") == "hw.yaml:2: baud_rate: unknown key");
}
