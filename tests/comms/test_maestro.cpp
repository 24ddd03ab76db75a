#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "comms/maestro.hpp"
#include "tests/comms/maestro_decoder.hpp"

namespace maestro = aw::comms::maestro;
using maestro::Target;

namespace {

std::vector<std::uint8_t> bytes_of(const maestro::Frame& f) {
  return {f.begin(), f.end()};
}

aw::test::DecodedCommand decode_one(const maestro::Frame& f) {
  const aw::test::DecodedStream s = aw::test::decode_maestro(f.view());
  REQUIRE(s.errors.empty());
  REQUIRE(s.commands.size() == 1);
  return s.commands.front();
}

}  // namespace

TEST_CASE("six targets give the thesis's 15-byte Set Multiple Targets frame") {
  // Thesis 8.2.1: 0x9F, 6, channel 0, then target & 0x7F, (target >> 7) & 0x7F each.
  // 6000 = 0b101110 1110000 -> 0x70, 0x2E (Maestro guide's own example for 1500 us).
  const std::array<Target, 6> targets{Target::quarter_us(6000),   Target::quarter_us(4000),
                                      Target::quarter_us(8000),   Target::quarter_us(1),
                                      Target::quarter_us(0x3FFF), Target::quarter_us(7040)};
  const std::vector<std::uint8_t> expected{0x9F, 0x06, 0x00, 0x70, 0x2E, 0x20, 0x1F, 0x40,
                                           0x3E, 0x01, 0x00, 0x7F, 0x7F, 0x00, 0x37};
  CHECK(bytes_of(maestro::set_multiple_targets(0, targets)) == expected);
}

TEST_CASE("a target beyond 14 bits is refused, never truncated") {
  CHECK_THROWS_AS(Target::quarter_us(0x4000), std::invalid_argument);
  CHECK_THROWS_AS(Target::pulse_us(4096.0), std::invalid_argument);
}

TEST_CASE("target 0 (stop pulses) exists only when asked for by name") {
  CHECK_THROWS_AS(Target::quarter_us(0), std::invalid_argument);
  // 0.1 us rounds to 0 quarter-microseconds: refused rather than silently stopping pulses.
  CHECK_THROWS_AS(Target::pulse_us(0.1), std::invalid_argument);
  CHECK_THROWS_AS(Target::pulse_us(-1500.0), std::invalid_argument);
  CHECK_THROWS_AS(Target::pulse_us(std::numeric_limits<double>::quiet_NaN()),
                  std::invalid_argument);
  CHECK_THROWS_AS(Target::pulse_us(std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK(Target::stop_pulses().stops_pulses());
  CHECK(Target::stop_pulses().value() == 0);
  // The Maestro guide's example: channel 3 off, channel 4 neutral.
  const std::array<Target, 2> off_and_neutral{Target::stop_pulses(), Target::pulse_us(1500.0)};
  CHECK(bytes_of(maestro::set_multiple_targets(3, off_and_neutral)) ==
        std::vector<std::uint8_t>{0x9F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E});
}

TEST_CASE("try_pulse_us refuses what pulse_us refuses, without throwing") {
  CHECK_FALSE(Target::try_pulse_us(std::numeric_limits<double>::quiet_NaN()).has_value());
  CHECK_FALSE(Target::try_pulse_us(0.1).has_value());
  CHECK_FALSE(Target::try_pulse_us(4096.0).has_value());
  CHECK(Target::try_pulse_us(4095.75) == Target::quarter_us(0x3FFF));
  CHECK(Target::try_pulse_us(0.25) == Target::quarter_us(1));
}

TEST_CASE("pulse widths convert to quarter-microseconds") {
  CHECK(Target::pulse_us(1500.0).value() == 6000);
  CHECK(Target::pulse_us(1000.25).value() == 4001);
  CHECK(Target::pulse_us(992.0).value() == 3968);
}

TEST_CASE("Set Target matches the Maestro guide's example byte for byte") {
  // Guide 5.e: channel 2 to 1500 us is 0x84, 0x02, 0x70, 0x2E.
  CHECK(bytes_of(maestro::set_target(2, Target::pulse_us(1500.0))) ==
        std::vector<std::uint8_t>{0x84, 0x02, 0x70, 0x2E});
}

TEST_CASE("Set Speed matches the Maestro guide's example byte for byte") {
  // Guide 5.e: speed 140 on channel 5 is 0x87, 0x05, 0x0C, 0x01.
  CHECK(bytes_of(maestro::set_speed(5, 140)) == std::vector<std::uint8_t>{0x87, 0x05, 0x0C, 0x01});
  CHECK_THROWS_AS(maestro::set_speed(5, 0x4000), std::invalid_argument);
}

TEST_CASE("Set Acceleration is limited to the guide's 0..255") {
  CHECK(bytes_of(maestro::set_acceleration(1, 255)) ==
        std::vector<std::uint8_t>{0x89, 0x01, 0x7F, 0x01});
  CHECK_THROWS_AS(maestro::set_acceleration(1, 256), std::invalid_argument);
}

TEST_CASE("Pololu protocol frames: 0xAA, device number, command with bit 7 cleared") {
  const auto pololu = maestro::Addressing::pololu_protocol(12);
  // Guide 5.c: the Pololu form of Set Target for device 12, channel 2, 1500 us.
  CHECK(bytes_of(maestro::set_target(2, Target::pulse_us(1500.0), pololu)) ==
        std::vector<std::uint8_t>{0xAA, 0x0C, 0x04, 0x02, 0x70, 0x2E});
  CHECK(bytes_of(maestro::get_errors(pololu)) == std::vector<std::uint8_t>{0xAA, 0x0C, 0x21});
  CHECK(bytes_of(maestro::go_home(pololu)) == std::vector<std::uint8_t>{0xAA, 0x0C, 0x22});
  CHECK(bytes_of(maestro::get_position(7, pololu)) ==
        std::vector<std::uint8_t>{0xAA, 0x0C, 0x10, 0x07});
  CHECK_THROWS_AS(maestro::Addressing::pololu_protocol(128), std::invalid_argument);
}

TEST_CASE("channel ranges beyond the 24-channel Maestro are refused") {
  const std::array<Target, 6> six{Target::quarter_us(6000), Target::quarter_us(6000),
                                  Target::quarter_us(6000), Target::quarter_us(6000),
                                  Target::quarter_us(6000), Target::quarter_us(6000)};
  CHECK_NOTHROW(maestro::set_multiple_targets(18, six));
  CHECK_THROWS_AS(maestro::set_multiple_targets(19, six), std::invalid_argument);
  CHECK_THROWS_AS(maestro::set_multiple_targets(0, std::span<const Target>{}),
                  std::invalid_argument);
  CHECK_THROWS_AS(maestro::set_target(24, Target::quarter_us(6000)), std::invalid_argument);
  CHECK_THROWS_AS(maestro::get_position(24), std::invalid_argument);
}

TEST_CASE("every command decodes, with the guide's decoder, to what was asked") {
  const auto pololu = maestro::Addressing::pololu_protocol(5);
  for (const auto addressing : {maestro::Addressing::compact(), pololu}) {
    const std::optional<int> device =
        addressing.pololu ? std::optional<int>(5) : std::optional<int>();
    CAPTURE(addressing.pololu);

    // Every 14-bit target survives the round trip through the guide's arithmetic.
    std::vector<Target> all(24, Target::quarter_us(1));
    for (std::uint16_t v = 1; v <= maestro::max_14_bit; v = static_cast<std::uint16_t>(v + 97)) {
      all[v % 24] = Target::quarter_us(v);
      const auto d = decode_one(maestro::set_multiple_targets(0, all, addressing));
      CHECK(d.name == "set_multiple_targets");
      CHECK(d.device == device);
      CHECK(d.channel == 0);
      REQUIRE(d.values.size() == 24);
      for (std::size_t k = 0; k < 24; ++k) CHECK(d.values[k] == all[k].value());
    }

    auto d = decode_one(maestro::set_target(11, Target::quarter_us(0x3FFF), addressing));
    CHECK(d.name == "set_target");
    CHECK(d.device == device);
    CHECK(d.channel == 11);
    CHECK(d.values == std::vector<int>{0x3FFF});

    d = decode_one(maestro::set_speed(3, 1234, addressing));
    CHECK(d.name == "set_speed");
    CHECK(d.channel == 3);
    CHECK(d.values == std::vector<int>{1234});

    d = decode_one(maestro::set_acceleration(4, 200, addressing));
    CHECK(d.name == "set_acceleration");
    CHECK(d.channel == 4);
    CHECK(d.values == std::vector<int>{200});

    d = decode_one(maestro::get_position(23, addressing));
    CHECK(d.name == "get_position");
    CHECK(d.channel == 23);
    CHECK(d.values.empty());

    CHECK(decode_one(maestro::get_errors(addressing)).name == "get_errors");
    CHECK(decode_one(maestro::go_home(addressing)).name == "go_home");
  }
}

TEST_CASE("the decoder flags a truncated frame, so it can catch a broken encoder") {
  const auto frame = maestro::set_target(2, Target::pulse_us(1500.0));
  const std::vector<std::uint8_t> cut{frame.begin(), frame.end() - 1};
  const auto s = aw::test::decode_maestro(cut);
  CHECK(s.commands.empty());
  CHECK(s.errors.size() == 1);
}

TEST_CASE("Get Position reply: low 8 bits then high 8 bits") {
  // 6000 = 0x1770: the reply is full bytes 0x70, 0x17 (not 7-bit pairs).
  const std::array<std::uint8_t, 2> reply{0x70, 0x17};
  CHECK(maestro::parse_position(reply) == 6000);
  const std::array<std::uint8_t, 2> max{0xFF, 0xFF};
  CHECK(maestro::parse_position(max) == 0xFFFF);
}

TEST_CASE("Get Errors reply decodes into the guide's named error bits") {
  // Bits 0-7 first: 0x10 is bit 4 (serial protocol), 0x01 in the second byte is bit 8.
  const std::array<std::uint8_t, 2> reply{0x11, 0x01};
  const maestro::ErrorFlags e = maestro::parse_errors(reply);
  CHECK(e.any());
  CHECK(e.has(maestro::Error::serial_signal));
  CHECK(e.has(maestro::Error::serial_protocol));
  CHECK(e.has(maestro::Error::script_program_counter));
  CHECK_FALSE(e.has(maestro::Error::serial_timeout));
  CHECK(e.names() ==
        std::vector<std::string>{"serial_signal", "serial_protocol", "script_program_counter"});
  const std::array<std::uint8_t, 2> none{0x00, 0x00};
  CHECK_FALSE(maestro::parse_errors(none).any());
  const std::array<std::uint8_t, 2> undefined{0x00, 0x80};
  CHECK(maestro::parse_errors(undefined).names() == std::vector<std::string>{"unknown_bit_15"});
}
