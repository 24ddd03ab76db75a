// An independent decoder of the Maestro's serial command stream, written from the Pololu
// Maestro Servo Controller User's Guide (5.c "Command Protocols", 5.e "Serial Servo
// Commands") and sharing nothing with comms/maestro.cpp: it reads bytes the way the
// Maestro's firmware would, so tests check the encoder against the guide, not against
// itself.
//
// The guide's rules used here:
//  - a command byte has its most significant bit set, a data byte has it clear;
//  - compact protocol: command byte, data bytes;
//  - Pololu protocol: 0xAA, device number (data byte), command byte with bit 7 cleared,
//    data bytes;
//  - a 14-bit quantity is two data bytes, low 7 bits first: value = low + 128 * high;
//  - Set Multiple Targets: count, first channel, then count pairs of target bytes;
//  - a data byte with bit 7 set, or a command cut short, is a protocol error.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aw::test {

struct DecodedCommand {
  std::string name;           // "set_target", "set_multiple_targets", ...
  std::optional<int> device;  // set for the Pololu protocol
  int channel = -1;           // first channel for set_multiple_targets
  std::vector<int> values;    // targets, speed or acceleration
};

struct DecodedStream {
  std::vector<DecodedCommand> commands;
  std::vector<std::string> errors;  // protocol errors, as the Maestro would flag them
};

namespace detail {

// What follows each command byte (guide 5.e): the name and the fixed layout, or
// "multiple" for Set Multiple Targets whose length depends on its count byte.
struct CommandShape {
  int code;
  const char* name;
  bool has_channel;
  int value_count;  // number of 14-bit values after the channel
};

inline const CommandShape* shape_of(int code) {
  static const CommandShape shapes[] = {
      {0x84, "set_target", true, 1},
      {0x87, "set_speed", true, 1},
      {0x89, "set_acceleration", true, 1},
      {0x90, "get_position", true, 0},
      {0x9F, "set_multiple_targets", true, -1},
      {0xA1, "get_errors", false, 0},
      {0xA2, "go_home", false, 0},
  };
  for (const CommandShape& s : shapes) {
    if (s.code == code) return &s;
  }
  return nullptr;
}

inline bool is_data(std::uint8_t b) {
  return b < 128;
}

}  // namespace detail

inline DecodedStream decode_maestro(std::span<const std::uint8_t> bytes) {
  DecodedStream out;
  std::size_t i = 0;
  const std::size_t n = bytes.size();
  // Takes the next data byte, or records the error and leaves i at the offending byte.
  auto data = [&](int& into, const std::string& what) {
    if (i >= n) {
      out.errors.push_back(what + ": stream ends inside the command");
      return false;
    }
    if (!detail::is_data(bytes[i])) {
      out.errors.push_back(what + ": command byte where a data byte belongs");
      return false;
    }
    into = bytes[i++];
    return true;
  };
  while (i < n) {
    DecodedCommand cmd;
    int code = bytes[i];
    if (detail::is_data(bytes[i])) {
      out.errors.push_back("data byte " + std::to_string(code) + " outside a command");
      ++i;
      continue;
    }
    ++i;
    if (code == 0xAA) {
      int device = 0;
      int low_command = 0;
      if (!data(device, "pololu device number") || !data(low_command, "pololu command")) continue;
      cmd.device = device;
      code = low_command + 128;
    }
    const detail::CommandShape* shape = detail::shape_of(code);
    if (shape == nullptr) {
      out.errors.push_back("unknown command " + std::to_string(code));
      continue;
    }
    cmd.name = shape->name;
    bool complete = true;
    int count = shape->value_count;
    if (count < 0) complete = data(count, cmd.name + " count");
    if (complete && shape->has_channel) complete = data(cmd.channel, cmd.name + " channel");
    for (int k = 0; complete && k < count; ++k) {
      int low = 0;
      int high = 0;
      complete = data(low, cmd.name + " low bits") && data(high, cmd.name + " high bits");
      if (complete) cmd.values.push_back(low + 128 * high);
    }
    if (complete) out.commands.push_back(cmd);
  }
  return out;
}

}  // namespace aw::test
