#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "comms/maestro_link.hpp"
#include "tests/comms/maestro_decoder.hpp"
#include "tests/comms/pty_peer.hpp"

using aw::comms::LinkState;
using aw::comms::MaestroLink;
using aw::comms::MaestroLinkConfig;
using aw::comms::MaestroModel;
using aw::comms::SerialPort;
using aw::comms::SteadyClock;
using aw::comms::validate;
using aw::comms::WriteResult;
using aw::comms::maestro::Target;
using aw::test::DecodedCommand;
using aw::test::PtyPeer;
using namespace std::chrono_literals;

namespace {

aw::comms::SerialConfig port_config(const std::string& device) {
  aw::comms::SerialConfig c;
  c.device = device;
  c.reconnect_first = 100ms;
  c.reconnect_max = 100ms;
  return c;
}

// What the peer has received once `expected` commands came (or 3 s passed), decoded with
// the guide's decoder; fails on a protocol error.
std::vector<DecodedCommand> received_commands(PtyPeer& peer, std::size_t expected) {
  const auto give_up = SteadyClock::now() + 3s;
  std::vector<std::uint8_t> bytes;
  aw::test::DecodedStream decoded;
  do {
    const auto chunk = peer.read_all(10ms);
    bytes.insert(bytes.end(), chunk.begin(), chunk.end());
    decoded = aw::test::decode_maestro(bytes);
  } while (decoded.commands.size() < expected && SteadyClock::now() < give_up);
  const auto rest = peer.read_all(20ms);
  bytes.insert(bytes.end(), rest.begin(), rest.end());
  decoded = aw::test::decode_maestro(bytes);
  CHECK(decoded.errors.empty());
  return decoded.commands;
}

const std::array<Target, 6> neutral{Target::quarter_us(6000), Target::quarter_us(6000),
                                    Target::quarter_us(6000), Target::quarter_us(6000),
                                    Target::quarter_us(6000), Target::quarter_us(6000)};

MaestroLinkConfig quiet_config() {
  MaestroLinkConfig c;
  c.read_replies = false;  // no Get Errors in the byte stream unless a test asks
  c.speed = 140;
  c.acceleration = 20;
  return c;
}

}  // namespace

TEST_CASE("speed and acceleration go out for every servo before the first targets") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLink link(port, quiet_config());
  CHECK(link.send_targets(neutral) == WriteResult::sent);

  const auto cmds = received_commands(peer, 13);
  REQUIRE(cmds.size() == 13);
  for (int ch = 0; ch < 6; ++ch) {
    const DecodedCommand& speed = cmds[static_cast<std::size_t>(2 * ch)];
    const DecodedCommand& accel = cmds[static_cast<std::size_t>(2 * ch + 1)];
    CHECK(speed.name == "set_speed");
    CHECK(speed.channel == ch);
    CHECK(speed.values == std::vector<int>{140});
    CHECK(accel.name == "set_acceleration");
    CHECK(accel.channel == ch);
    CHECK(accel.values == std::vector<int>{20});
  }
  CHECK(cmds[12].name == "set_multiple_targets");
  CHECK(cmds[12].values == std::vector<int>(6, 6000));

  // Only once per connection.
  CHECK(link.send_targets(neutral) == WriteResult::sent);
  CHECK(received_commands(peer, 1).size() == 1);
  CHECK(link.counters().startups_sent == 1);
}

TEST_CASE("after a reconnect the start-up block is sent again, first") {
  aw::test::DeviceLink device;
  PtyPeer first;
  device.point_at(first.slave_path());
  SerialPort port(port_config(device.path()));
  MaestroLink link(port, quiet_config());
  link.send_targets(neutral);
  received_commands(first, 13);
  first.close();
  const auto t0 = SteadyClock::now();
  link.service(t0);
  CHECK(port.state() == LinkState::reconnecting);

  PtyPeer second;
  device.point_at(second.slave_path());
  link.service(t0 + 100ms);
  REQUIRE(port.state() == LinkState::connected);
  CHECK(link.send_targets(neutral, t0 + 110ms) == WriteResult::sent);
  const auto cmds = received_commands(second, 13);
  REQUIRE(cmds.size() == 13);
  CHECK(cmds.front().name == "set_speed");
  CHECK(cmds.back().name == "set_multiple_targets");
  CHECK(link.counters().startups_sent == 2);
}

TEST_CASE("a Micro Maestro gets six Set Target commands, never Set Multiple Targets") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLinkConfig config = quiet_config();
  config.model = MaestroModel::micro_maestro_6;
  MaestroLink link(port, config);
  const std::array<Target, 6> targets{Target::quarter_us(4000), Target::quarter_us(5000),
                                      Target::quarter_us(6000), Target::quarter_us(7000),
                                      Target::quarter_us(8000), Target::quarter_us(4500)};
  CHECK(link.send_targets(targets) == WriteResult::sent);
  const auto cmds = received_commands(peer, 18);
  REQUIRE(cmds.size() == 12 + 6);
  for (int ch = 0; ch < 6; ++ch) {
    const DecodedCommand& c = cmds[static_cast<std::size_t>(12 + ch)];
    CHECK(c.name == "set_target");
    CHECK(c.channel == ch);
    CHECK(c.values == std::vector<int>{targets[static_cast<std::size_t>(ch)].value()});
  }
  CHECK(port.counters().frames_sent == 2);  // start-up block, then the six as one write

  config.first_channel = 1;  // channels 1..6 do not exist on a 6-channel Maestro
  CHECK_THROWS_AS(MaestroLink(port, config), std::invalid_argument);
}

TEST_CASE("servos wired to any channels: each target reaches its own servo's channel") {
  // What every channel is last told, replaying the commands as the Maestro would.
  const auto channel_targets = [](const std::vector<DecodedCommand>& cmds) {
    std::array<int, 24> on{};
    for (const DecodedCommand& c : cmds) {
      if (c.name == "set_target" || c.name == "set_multiple_targets") {
        for (std::size_t k = 0; k < c.values.size(); ++k) {
          on[static_cast<std::size_t>(c.channel) + k] = c.values[k];
        }
      }
    }
    return on;
  };
  const std::array<Target, 6> targets{Target::quarter_us(4000), Target::quarter_us(5000),
                                      Target::quarter_us(6000), Target::quarter_us(7000),
                                      Target::quarter_us(8000), Target::quarter_us(4500)};
  // In order with gaps, reversed, and a swap: servo i on channels[i].
  const std::vector<std::vector<std::uint8_t>> wirings = {
      {0, 1, 2, 7, 9, 10}, {11, 10, 9, 8, 7, 6}, {5, 1, 2, 3, 4, 0}};
  const std::vector<std::size_t> runs = {3, 6, 3};  // runs of consecutive channels
  for (std::size_t w = 0; w < wirings.size(); ++w) {
    CAPTURE(w);
    PtyPeer peer;
    SerialPort port(port_config(peer.slave_path()));
    MaestroLinkConfig config = quiet_config();
    config.channels = wirings[w];
    MaestroLink link(port, config);
    REQUIRE(link.send_targets(targets) == WriteResult::sent);
    const auto cmds = received_commands(peer, 12 + runs[w]);
    REQUIRE(cmds.size() == 12 + runs[w]);
    for (std::size_t i = 0; i < 6; ++i) {
      CHECK(cmds[2 * i].name == "set_speed");
      CHECK(cmds[2 * i].channel == wirings[w][i]);
    }
    const std::array<int, 24> on = channel_targets(cmds);
    int commanded = 0;
    for (std::size_t ch = 0; ch < on.size(); ++ch) commanded += on[ch] != 0 ? 1 : 0;
    CHECK(commanded == 6);  // no channel but the servos' is ever told anything
    for (std::size_t i = 0; i < 6; ++i) CHECK(on[wirings[w][i]] == targets[i].value());

    // Releasing stops the pulses on the servos' channels, and only there.
    REQUIRE(link.release_servos() == WriteResult::sent);
    const auto released = received_commands(peer, 6);
    REQUIRE(released.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
      CHECK(released[i].channel == wirings[w][i]);
      CHECK(released[i].values == std::vector<int>{0});
    }
  }

  MaestroLinkConfig config = quiet_config();
  config.channels = {0, 1, 2, 3, 4, 12};  // a 12-channel Maestro has channels 0..11
  CHECK_THROWS_WITH_AS(validate(config),
                       "maestro channel 12 (servo 6) is not on the 12-channel model",
                       std::invalid_argument);
  config.channels = {0, 1, 2, 3, 4, 1};
  CHECK_THROWS_WITH_AS(validate(config), "maestro channel 1 is given to servos 2 and 6",
                       std::invalid_argument);
}

TEST_CASE("Pololu-protocol addressing reaches the device number configured") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLinkConfig config = quiet_config();
  config.addressing = aw::comms::maestro::Addressing::pololu_protocol(7);
  MaestroLink link(port, config);
  link.send_targets(neutral);
  link.go_home();
  const auto cmds = received_commands(peer, 14);
  REQUIRE(cmds.size() == 14);
  for (const auto& c : cmds) CHECK(c.device == 7);
  CHECK(cmds.back().name == "go_home");
}

TEST_CASE("a target outside the servo limits rejects the whole frame, nothing is sent") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLink link(port, quiet_config());
  std::array<Target, 6> targets = neutral;
  targets[3] = Target::quarter_us(8001);  // 2000.25 us: past the default 2000 us limit
  CHECK(link.send_targets(targets) == WriteResult::dropped);
  const std::array<Target, 5> five{neutral[0], neutral[1], neutral[2], neutral[3], neutral[4]};
  CHECK(link.send_targets(five) == WriteResult::dropped);
  CHECK(link.counters().frames_rejected == 2);
  CHECK(port.counters().frames_sent == 0);
  CHECK(peer.read_all().empty());
}

TEST_CASE("release_servos is the one way to send target 0") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLink link(port, quiet_config());
  std::array<Target, 6> targets = neutral;
  targets[0] = Target::stop_pulses();
  CHECK(link.send_targets(targets) == WriteResult::dropped);  // below min_target
  CHECK(link.release_servos() == WriteResult::sent);
  const auto cmds = received_commands(peer, 18);
  REQUIRE(cmds.size() == 12 + 6);
  for (std::size_t i = 12; i < cmds.size(); ++i) {
    CHECK(cmds[i].name == "set_target");
    CHECK(cmds[i].values == std::vector<int>{0});
  }
}

TEST_CASE("Get Errors is polled at a low rate and its reply decoded") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLinkConfig config = quiet_config();
  config.read_replies = true;
  config.error_poll_period = 500ms;
  MaestroLink link(port, config);
  const auto t0 = SteadyClock::now();
  link.service(t0);
  auto cmds = received_commands(peer, 13);
  REQUIRE(cmds.size() == 13);  // start-up block, then the query
  CHECK(cmds.back().name == "get_errors");

  // The peer answers: bits 0-7 = 0x20 (serial timeout), bits 8-15 = 0x01 (program counter).
  peer.write({0x20, 0x01});
  for (int i = 0; i < 3000 && link.counters().error_replies == 0; ++i) {
    link.service(t0 + 1ms);
    ::usleep(1000);
  }
  CHECK(link.counters().error_replies == 1);
  CHECK(link.counters().error_reports == 1);
  CHECK(link.last_errors().has(aw::comms::maestro::Error::serial_timeout));
  CHECK(link.last_errors().has(aw::comms::maestro::Error::script_program_counter));
  CHECK_FALSE(link.last_errors().has(aw::comms::maestro::Error::serial_protocol));

  link.service(t0 + 499ms);  // not due yet
  CHECK(peer.read_all().empty());
  link.service(t0 + 500ms);
  cmds = received_commands(peer, 1);
  REQUIRE(cmds.size() == 1);
  CHECK(cmds[0].name == "get_errors");

  // No answer this time: counted as missing once the reply timeout passes, and the
  // register keeps the last reply's bits in errors_seen().
  link.service(t0 + 500ms + config.reply_timeout);
  CHECK(link.counters().missing_replies == 1);
  CHECK(link.errors_seen().has(aw::comms::maestro::Error::serial_timeout));
}

TEST_CASE("Get Position: query decoded by the peer, reply low byte then high byte") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLinkConfig config = quiet_config();
  config.read_replies = true;
  config.error_poll_period = 10s;
  MaestroLink link(port, config);
  const auto t0 = SteadyClock::now();
  link.service(t0);             // start-up and the first Get Errors
  received_commands(peer, 13);  // start-up and Get Errors
  peer.write({0x00, 0x00});
  for (int i = 0; i < 3000 && link.counters().error_replies == 0; ++i) {
    link.service(t0);
    ::usleep(1000);
  }
  REQUIRE(link.counters().error_replies == 1);
  CHECK_FALSE(link.last_errors().any());

  CHECK_FALSE(link.position(3).has_value());
  REQUIRE(link.request_position(3, t0));
  CHECK_FALSE(link.request_position(4, t0));  // one question at a time
  const auto cmds = received_commands(peer, 1);
  REQUIRE(cmds.size() == 1);
  CHECK(cmds[0].name == "get_position");
  CHECK(cmds[0].channel == 3);
  peer.write({0x70, 0x17});  // 0x1770 = 6000 quarter-us = 1500 us
  for (int i = 0; i < 3000 && !link.position(3).has_value(); ++i) {
    link.service(t0);
    ::usleep(1000);
  }
  CHECK(link.position(3) == std::optional<std::uint16_t>(6000));
  CHECK(link.counters().position_replies == 1);

  // A byte nobody asked for is counted and ignored.
  peer.write({0x55});
  for (int i = 0; i < 3000 && link.counters().unexpected_bytes == 0; ++i) {
    link.service(t0);
    ::usleep(1000);
  }
  CHECK(link.counters().unexpected_bytes == 1);
}

TEST_CASE("link settings that do not fit the Maestro are refused") {
  PtyPeer peer;
  SerialPort port(port_config(peer.slave_path()));
  MaestroLinkConfig c;
  c.acceleration = 256;
  CHECK_THROWS_AS(MaestroLink(port, c), std::invalid_argument);
  c = MaestroLinkConfig{};
  c.servo_count = 13;
  CHECK_THROWS_AS(MaestroLink(port, c), std::invalid_argument);
  c = MaestroLinkConfig{};
  c.min_target = Target::quarter_us(9000);
  CHECK_THROWS_AS(MaestroLink(port, c), std::invalid_argument);
}

TEST_CASE("a maestro section reads into the link settings, in the units its keys name") {
  const auto c = aw::comms::read_maestro_link_config(aw::YamlMap::load_string(R"(
model: micro_maestro_6
servo_count: 6
pololu_device_number: 12
speed_qus_per_10ms: 140
acceleration_qus_per_10ms_per_80ms: 20
min_pulse_us: 1000
max_pulse_us: 1900.5
read_replies: false
error_poll_period_s: 0.25
reply_timeout_s: 0.02
)",
                                                                              "hw.yaml"));
  CHECK(c.model == MaestroModel::micro_maestro_6);
  CHECK(c.servo_count == 6);
  CHECK(c.addressing.pololu);
  CHECK(c.addressing.device_number == 12);
  CHECK(c.speed == 140);
  CHECK(c.acceleration == 20);
  CHECK(c.min_target.value() == 4000);
  CHECK(c.max_target.value() == 7602);
  CHECK_FALSE(c.read_replies);
  CHECK(c.error_poll_period == 250ms);
  CHECK(c.reply_timeout == 20ms);

  // Defaults: the thesis's Mini Maestro 12, compact protocol, six servos from channel 0.
  const auto d = aw::comms::read_maestro_link_config(aw::YamlMap::load_string("{}", "hw.yaml"));
  CHECK(d.model == MaestroModel::mini_maestro_12);
  CHECK_FALSE(d.addressing.pololu);
  CHECK(d.servo_count == 6);
}

TEST_CASE("a bad maestro section is refused with file, line and key") {
  auto error_of = [](const std::string& yaml) -> std::string {
    try {
      aw::comms::read_maestro_link_config(aw::YamlMap::load_string(yaml, "hw.yaml"));
    } catch (const aw::YamlError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(error_of("model: micro_maestro_6\nfirst_channel: 2\nservo_count: 6\n")
            .find("hw.yaml:3: servo_count: must lie in [1, 4]") == 0);
  CHECK(error_of("model: maestro_99\n").find("hw.yaml:1: model: unknown Maestro") == 0);
  CHECK(error_of("acceleration_qus_per_10ms_per_80ms: 300\n").find("hw.yaml:1:") == 0);
  CHECK(error_of("servo_count: 2.5\n").find("servo_count: must be a whole number") !=
        std::string::npos);
  CHECK(error_of("min_pulse_us: 2100\n").find("max_pulse_us: must not be below") !=
        std::string::npos);
  CHECK(error_of("speed: 3\n") == "hw.yaml:1: speed: unknown key");
}
