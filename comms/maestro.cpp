#include "comms/maestro.hpp"

#include <cmath>

namespace aw::comms::maestro {
namespace {

// Appends bytes to a frame; the callers' checks keep every frame within capacity.
struct Writer {
  Frame frame;

  void byte(std::uint8_t b) { frame.bytes[frame.size++] = b; }
  // A 14-bit value as two 7-bit data bytes, low first (guide 5.e, Set Target).
  void value14(std::uint16_t v) {
    byte(static_cast<std::uint8_t>(v & 0x7F));
    byte(static_cast<std::uint8_t>((v >> 7) & 0x7F));
  }
};

// Starts a frame with the command in the chosen framing (guide 5.c).
Writer start(std::uint8_t command, Addressing addressing) {
  Writer w;
  if (addressing.pololu) {
    w.byte(pololu_start_byte);
    w.byte(addressing.device_number);
    w.byte(static_cast<std::uint8_t>(command & 0x7F));
  } else {
    w.byte(command);
  }
  return w;
}

void require_channel(std::uint8_t channel, const char* command) {
  if (channel >= max_channels) {
    throw std::invalid_argument(std::string(command) + ": channel " + std::to_string(channel) +
                                " beyond the Maestro's 24 channels");
  }
}

Frame channel_value(std::uint8_t command, const char* name, std::uint8_t channel,
                    std::uint16_t value, std::uint16_t max_value, Addressing addressing) {
  require_channel(channel, name);
  if (value > max_value) {
    throw std::invalid_argument(std::string(name) + ": value " + std::to_string(value) + " above " +
                                std::to_string(max_value));
  }
  Writer w = start(command, addressing);
  w.byte(channel);
  w.value14(value);
  return w.frame;
}

}  // namespace

Target Target::quarter_us(std::uint16_t value) {
  if (value == 0) {
    throw std::invalid_argument(
        "Maestro target 0 would stop the servo pulses; use Target::stop_pulses() for that");
  }
  if (value > max_14_bit) {
    throw std::invalid_argument("Maestro target " + std::to_string(value) + " exceeds 14 bits");
  }
  return Target(value);
}

std::optional<Target> Target::try_pulse_us(double microseconds) {
  const double quarters = std::round(microseconds * 4.0);
  // Written so that NaN fails the test too.
  if (!(quarters >= 1.0 && quarters <= max_14_bit)) return std::nullopt;
  return Target(static_cast<std::uint16_t>(quarters));
}

Target Target::pulse_us(double microseconds) {
  if (const std::optional<Target> t = try_pulse_us(microseconds)) return *t;
  throw std::invalid_argument("Maestro pulse width " + std::to_string(microseconds) +
                              " us is not a finite value in 0.25..4095.75 us");
}

Addressing Addressing::pololu_protocol(std::uint8_t device_number) {
  if (device_number > 0x7F) {
    throw std::invalid_argument("Maestro device number " + std::to_string(device_number) +
                                " above 127");
  }
  return {true, device_number};
}

Frame set_multiple_targets(std::uint8_t first_channel, std::span<const Target> targets,
                           Addressing addressing) {
  if (targets.empty() || first_channel + targets.size() > max_channels) {
    throw std::invalid_argument("Set Multiple Targets: channels " + std::to_string(first_channel) +
                                ".." + std::to_string(first_channel + targets.size()) +
                                " are not a non-empty range within 24 channels");
  }
  Writer w = start(cmd_set_multiple_targets, addressing);
  w.byte(static_cast<std::uint8_t>(targets.size()));
  w.byte(first_channel);
  for (const Target t : targets) w.value14(t.value());
  return w.frame;
}

Frame set_target(std::uint8_t channel, Target target, Addressing addressing) {
  return channel_value(cmd_set_target, "Set Target", channel, target.value(), max_14_bit,
                       addressing);
}

Frame set_speed(std::uint8_t channel, std::uint16_t speed, Addressing addressing) {
  return channel_value(cmd_set_speed, "Set Speed", channel, speed, max_14_bit, addressing);
}

Frame set_acceleration(std::uint8_t channel, std::uint16_t acceleration, Addressing addressing) {
  return channel_value(cmd_set_acceleration, "Set Acceleration", channel, acceleration,
                       max_acceleration, addressing);
}

Frame get_position(std::uint8_t channel, Addressing addressing) {
  require_channel(channel, "Get Position");
  Writer w = start(cmd_get_position, addressing);
  w.byte(channel);
  return w.frame;
}

Frame get_errors(Addressing addressing) {
  return start(cmd_get_errors, addressing).frame;
}

Frame go_home(Addressing addressing) {
  return start(cmd_go_home, addressing).frame;
}

std::uint16_t parse_position(std::span<const std::uint8_t, reply_size> reply) {
  return static_cast<std::uint16_t>(reply[0] | (reply[1] << 8));
}

ErrorFlags parse_errors(std::span<const std::uint8_t, reply_size> reply) {
  return ErrorFlags{static_cast<std::uint16_t>(reply[0] | (reply[1] << 8))};
}

std::vector<std::string> ErrorFlags::names() const {
  static constexpr std::array<const char*, 9> known{
      "serial_signal", "serial_overrun",    "serial_buffer_full",
      "serial_crc",    "serial_protocol",   "serial_timeout",
      "script_stack",  "script_call_stack", "script_program_counter"};
  std::vector<std::string> out;
  for (unsigned bit = 0; bit < 16; ++bit) {
    if ((bits & (1u << bit)) == 0) continue;
    out.emplace_back(bit < known.size() ? std::string(known[bit])
                                        : "unknown_bit_" + std::to_string(bit));
  }
  return out;
}

}  // namespace aw::comms::maestro
