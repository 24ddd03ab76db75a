// The Maestro driver: servo targets out, error register and positions in, over a
// SerialPort (thesis 8.5.3). The protocol bytes come from comms/maestro.hpp; this class
// adds only what needs state and a clock:
//  - after every (re)connect, Set Speed and Set Acceleration for each servo channel go
//    out before any target (Maestro guide 5.e), so a reconnected controller moves with
//    the same limits as before;
//  - each frame's targets go as one Set Multiple Targets command per run of servos on
//    consecutive channels (one for servos wired in order), or, on a Micro Maestro 6
//    (which has no 0x9F), as Set Target commands, all in a single write;
//  - a target outside [min_target, max_target] rejects the whole frame (counted); target
//    0, "stop pulses", goes out only through release_servos();
//  - when the port can be read, Get Errors is sent at a low rate and its two-byte reply
//    collected without blocking; Get Position is requested and collected the same way.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/yaml_reader.hpp"
#include "comms/maestro.hpp"
#include "comms/serial_port.hpp"

namespace aw::comms {

enum class MaestroModel { micro_maestro_6, mini_maestro_12, mini_maestro_18, mini_maestro_24 };
std::size_t channel_count(MaestroModel model);
bool has_set_multiple_targets(MaestroModel model);  // every model but the Micro Maestro

struct MaestroLinkConfig {
  MaestroModel model = MaestroModel::mini_maestro_12;  // the thesis's controller (8.2.1)
  std::uint8_t first_channel = 0;                      // servos s0..s5 on channels 0..5 (8.6)
  std::size_t servo_count = 6;
  // Servo i's channel, where the servos are wired otherwise: given, it replaces
  // first_channel and servo_count. Channels must be distinct.
  std::vector<std::uint8_t> channels;
  maestro::Addressing addressing = maestro::Addressing::compact();
  std::uint16_t speed = 0;         // Set Speed at start-up: 0.25 us / 10 ms, 0 = unlimited
  std::uint16_t acceleration = 0;  // Set Acceleration at start-up: 0..255, 0 = unlimited
  // The Maestro's default servo range, 992..2000 us.
  maestro::Target min_target = maestro::Target::quarter_us(3968);
  maestro::Target max_target = maestro::Target::quarter_us(8000);
  bool read_replies = true;  // false when only TX is wired: no queries are sent
  std::chrono::milliseconds error_poll_period{500};
  std::chrono::milliseconds reply_timeout{50};
};

// Throws std::invalid_argument naming the field when the channels do not fit the model or
// repeat,
// speed or acceleration are out of range, min_target > max_target or a period is not
// positive.
void validate(const MaestroLinkConfig& config);

// Reads a `maestro:` section; every key is optional (defaults above):
//   model: micro_maestro_6 | mini_maestro_12 | mini_maestro_18 | mini_maestro_24
//   first_channel, servo_count
//   pololu_device_number   (present: Pololu protocol to that device; absent: compact)
//   speed_qus_per_10ms, acceleration_qus_per_10ms_per_80ms
//   min_pulse_us, max_pulse_us, read_replies, error_poll_period_s, reply_timeout_s
// Throws aw::YamlError naming file, line and key.
MaestroLinkConfig read_maestro_link_config(const YamlMap& section);

struct MaestroCounters {
  std::uint64_t frames_rejected = 0;  // a target outside the limits, or the wrong count
  std::uint64_t startups_sent = 0;    // speed/acceleration blocks, one per connection
  std::uint64_t error_replies = 0;    // Get Errors replies received
  std::uint64_t error_reports = 0;    // ... of which reported at least one error
  std::uint64_t position_replies = 0;
  std::uint64_t missing_replies = 0;   // no full reply within reply_timeout
  std::uint64_t unexpected_bytes = 0;  // bytes that answered no question
};

class MaestroLink {
 public:
  // Validates the config; the port stays owned by the caller and must outlive the link.
  MaestroLink(SerialPort& port, MaestroLinkConfig config);

  // Sends one frame of targets, one per servo channel in order. Returns dropped for a
  // rejected frame (count or limits) without writing anything.
  WriteResult send_targets(std::span<const maestro::Target> targets,
                           SteadyClock::time_point now = SteadyClock::now());
  // Stops the pulses on every servo channel (the servos go limp): the only way target 0
  // is sent.
  WriteResult release_servos(SteadyClock::time_point now = SteadyClock::now());
  // Go Home: the Maestro moves every servo to its configured home position.
  WriteResult go_home(SteadyClock::time_point now = SteadyClock::now());
  // Asks for one channel's position; the answer appears in position() after service().
  // Returns false when replies are not read, a query is already waiting, or the port is
  // down.
  bool request_position(std::uint8_t channel, SteadyClock::time_point now = SteadyClock::now());

  // Once per frame: services the port, sends the start-up block after a (re)connect,
  // collects replies without waiting, and sends Get Errors when due.
  void service(SteadyClock::time_point now = SteadyClock::now());

  const MaestroCounters& counters() const { return counters_; }
  // The last Get Errors reply (the Maestro clears its register when asked).
  maestro::ErrorFlags last_errors() const { return last_errors_; }
  // Every error bit reported since the link was made.
  maestro::ErrorFlags errors_seen() const { return errors_seen_; }
  // The last position read for a channel, in quarter-microseconds.
  std::optional<std::uint16_t> position(std::uint8_t channel) const;
  const SerialPort& port() const { return port_; }

 private:
  enum class Query { none, errors, position };

  WriteResult write(std::span<const std::uint8_t> bytes, SteadyClock::time_point now);
  void send_startup_if_new_connection();
  bool ask(Query query, std::span<const std::uint8_t> frame, std::uint8_t channel,
           SteadyClock::time_point now);
  void collect_replies(SteadyClock::time_point now);

  SerialPort& port_;
  MaestroLinkConfig config_;  // with channels filled in, servo i on channels[i]
  MaestroCounters counters_;
  std::uint64_t startup_for_connect_ = 0;  // the port's connects count it was sent for
  maestro::ErrorFlags last_errors_;
  maestro::ErrorFlags errors_seen_;
  std::array<std::optional<std::uint16_t>, maestro::max_channels> positions_{};
  Query waiting_for_ = Query::none;
  std::uint8_t query_channel_ = 0;
  std::array<std::uint8_t, maestro::reply_size> reply_{};
  std::size_t reply_bytes_ = 0;
  SteadyClock::time_point reply_deadline_{};
  SteadyClock::time_point next_error_poll_{};
};

}  // namespace aw::comms
