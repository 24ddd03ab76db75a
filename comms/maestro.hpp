// Pololu Maestro serial protocol (thesis 8.2.1; Pololu Maestro Servo Controller User's
// Guide, sections 5.c "Command Protocols" and 5.e "Serial Servo Commands").
//
// Every command is a command byte (most significant bit set) followed by data bytes
// (most significant bit clear). A 14-bit value v travels as two data bytes:
//     low = v & 0x7F,  high = (v >> 7) & 0x7F,  v = low + 128 * high.
// Compact protocol: command byte first. Pololu protocol (several devices on one line):
//     0xAA, device number, command & 0x7F, data...
// Servo targets are in quarter-microseconds (6000 = 1500 us pulse). A target of 0 tells
// the Maestro to stop sending pulses (the servo goes limp), so Target cannot hold 0 unless
// made by Target::stop_pulses().
//
// Pure encoding and decoding: no I/O here. Frames live in a fixed std::array, so encoding
// never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace aw::comms::maestro {

// Command bytes (compact protocol), Maestro guide 5.e.
inline constexpr std::uint8_t cmd_set_target = 0x84;
inline constexpr std::uint8_t cmd_set_speed = 0x87;
inline constexpr std::uint8_t cmd_set_acceleration = 0x89;
inline constexpr std::uint8_t cmd_get_position = 0x90;
inline constexpr std::uint8_t cmd_set_multiple_targets = 0x9F;
inline constexpr std::uint8_t cmd_get_errors = 0xA1;
inline constexpr std::uint8_t cmd_go_home = 0xA2;
inline constexpr std::uint8_t pololu_start_byte = 0xAA;

inline constexpr std::size_t max_channels = 24;         // Mini Maestro 24
inline constexpr std::uint16_t max_14_bit = 0x3FFF;     // largest value two data bytes carry
inline constexpr std::uint16_t max_acceleration = 255;  // guide 5.e, Set Acceleration
inline constexpr std::size_t reply_size = 2;            // Get Position and Get Errors

// A servo pulse width in quarter-microseconds, 1..16383, or the explicit "stop pulses" 0.
class Target {
 public:
  // Throws std::invalid_argument for 0 (use stop_pulses()) or a value above 16383.
  static Target quarter_us(std::uint16_t value);
  // Rounds a pulse width in microseconds to quarter-microseconds; throws for a value that
  // is not finite or does not give 1..16383.
  static Target pulse_us(double microseconds);
  // The same without exceptions, for the real-time loop: nullopt where pulse_us throws.
  static std::optional<Target> try_pulse_us(double microseconds);
  // The Maestro stops sending pulses on the channel: only ever asked for explicitly.
  static constexpr Target stop_pulses() { return Target(0); }

  constexpr std::uint16_t value() const { return quarter_us_; }
  constexpr bool stops_pulses() const { return quarter_us_ == 0; }
  friend constexpr bool operator==(Target, Target) = default;

 private:
  explicit constexpr Target(std::uint16_t v) : quarter_us_(v) {}
  std::uint16_t quarter_us_;
};

// Which of the two framings the Maestro is addressed with (guide 5.c).
struct Addressing {
  bool pololu = false;              // false: compact protocol
  std::uint8_t device_number = 12;  // the Maestro's factory default; 0..127

  static constexpr Addressing compact() { return {}; }
  // Throws std::invalid_argument for a device number above 127.
  static Addressing pololu_protocol(std::uint8_t device_number);
};

// One encoded command: room for the largest, Set Multiple Targets for 24 channels in the
// Pololu protocol (5 header bytes + 2 per target).
struct Frame {
  static constexpr std::size_t capacity = 5 + 2 * max_channels;
  std::array<std::uint8_t, capacity> bytes{};
  std::size_t size = 0;

  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
  const std::uint8_t* begin() const { return bytes.data(); }
  const std::uint8_t* end() const { return bytes.data() + size; }
};

// Set Multiple Targets 0x9F, count, first channel, then low/high per target (Mini Maestro
// 12/18/24 only). Six targets from channel 0 give the thesis's 15-byte frame. Throws
// std::invalid_argument for no targets or a channel range beyond 24 channels.
Frame set_multiple_targets(std::uint8_t first_channel, std::span<const Target> targets,
                           Addressing addressing = Addressing::compact());
// Set Target 0x84, channel, low, high (every Maestro; the Micro Maestro 6 has no 0x9F).
Frame set_target(std::uint8_t channel, Target target,
                 Addressing addressing = Addressing::compact());
// Set Speed 0x87, channel, low, high: units of 0.25 us per 10 ms, 0 = unlimited.
Frame set_speed(std::uint8_t channel, std::uint16_t speed,
                Addressing addressing = Addressing::compact());
// Set Acceleration 0x89, channel, low, high: units of 0.25 us per 10 ms per 80 ms,
// 0 = unlimited, at most 255.
Frame set_acceleration(std::uint8_t channel, std::uint16_t acceleration,
                       Addressing addressing = Addressing::compact());
// Get Position 0x90, channel: the Maestro answers with two bytes (parse_position).
Frame get_position(std::uint8_t channel, Addressing addressing = Addressing::compact());
// Get Errors 0xA1: the Maestro answers with two bytes (parse_errors) and clears them.
Frame get_errors(Addressing addressing = Addressing::compact());
// Go Home 0xA2: every servo to its configured home position, as after an error.
Frame go_home(Addressing addressing = Addressing::compact());

// The reply to Get Position: position low 8 bits, then high 8 bits (full bytes, not
// 7-bit), in quarter-microseconds for a servo channel.
std::uint16_t parse_position(std::span<const std::uint8_t, reply_size> reply);

// The Maestro's error register (guide 4.e "Errors"): one bit per error.
enum class Error : std::uint16_t {
  serial_signal = 1u << 0,           // stop bit not where expected (baud rate mismatch)
  serial_overrun = 1u << 1,          // UART's hardware buffer overflowed
  serial_buffer_full = 1u << 2,      // firmware's RX buffer overflowed, a byte was lost
  serial_crc = 1u << 3,              // CRC byte did not match (CRC-enabled mode)
  serial_protocol = 1u << 4,         // malformed command, or a command cut by another
  serial_timeout = 1u << 5,          // no valid command within the serial timeout
  script_stack = 1u << 6,            // script stack over- or underflow
  script_call_stack = 1u << 7,       // script call stack over- or underflow
  script_program_counter = 1u << 8,  // script jumped out of its program
};

struct ErrorFlags {
  std::uint16_t bits = 0;

  bool has(Error e) const { return (bits & static_cast<std::uint16_t>(e)) != 0; }
  bool any() const { return bits != 0; }
  // The names of the set bits ("serial_protocol", ...); bits the guide does not define
  // are named "unknown_bit_N".
  std::vector<std::string> names() const;
};

// The reply to Get Errors: error bits 0-7, then bits 8-15.
ErrorFlags parse_errors(std::span<const std::uint8_t, reply_size> reply);

}  // namespace aw::comms::maestro
