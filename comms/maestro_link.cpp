#include "comms/maestro_link.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aw::comms {
namespace {

// Several encoded commands joined into one write, so that nothing can come between them.
template <std::size_t N>
struct Batch {
  std::array<std::uint8_t, N> bytes{};
  std::size_t size = 0;

  void add(const maestro::Frame& frame) {
    for (const std::uint8_t b : frame) bytes[size++] = b;
  }
  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

// Two commands of at most 6 bytes (Pololu framing) per channel.
using StartupBatch = Batch<2 * 6 * maestro::max_channels>;
// A command per channel at most: Set Target, 6 bytes (Pololu framing), or Set Multiple
// Targets of one channel, 7.
using SetTargetBatch = Batch<7 * maestro::max_channels>;

// The channels a config drives, servo by servo.
std::vector<std::uint8_t> servo_channels(const MaestroLinkConfig& c) {
  if (!c.channels.empty()) return c.channels;
  std::vector<std::uint8_t> channels(c.servo_count);
  for (std::size_t i = 0; i < c.servo_count; ++i) {
    channels[i] = static_cast<std::uint8_t>(c.first_channel + i);
  }
  return channels;
}

}  // namespace

std::size_t channel_count(MaestroModel model) {
  switch (model) {
    case MaestroModel::micro_maestro_6: return 6;
    case MaestroModel::mini_maestro_12: return 12;
    case MaestroModel::mini_maestro_18: return 18;
    case MaestroModel::mini_maestro_24: return 24;
  }
  return 0;
}

bool has_set_multiple_targets(MaestroModel model) {
  return model != MaestroModel::micro_maestro_6;
}

void validate(const MaestroLinkConfig& c) {
  if (!c.channels.empty()) {
    if (c.channels.size() > maestro::max_channels) {
      throw std::invalid_argument("maestro channels: " + std::to_string(c.channels.size()) +
                                  " servos, more than any Maestro has channels");
    }
    for (std::size_t i = 0; i < c.channels.size(); ++i) {
      if (c.channels[i] >= channel_count(c.model)) {
        throw std::invalid_argument("maestro channel " + std::to_string(c.channels[i]) +
                                    " (servo " + std::to_string(i + 1) + ") is not on the " +
                                    std::to_string(channel_count(c.model)) + "-channel model");
      }
      for (std::size_t k = 0; k < i; ++k) {
        if (c.channels[k] == c.channels[i]) {
          throw std::invalid_argument("maestro channel " + std::to_string(c.channels[i]) +
                                      " is given to servos " + std::to_string(k + 1) + " and " +
                                      std::to_string(i + 1));
        }
      }
    }
  } else if (c.servo_count == 0 || c.first_channel + c.servo_count > channel_count(c.model)) {
    throw std::invalid_argument("maestro channels " + std::to_string(c.first_channel) + " + " +
                                std::to_string(c.servo_count) + " servos do not fit the " +
                                std::to_string(channel_count(c.model)) + "-channel model");
  }
  if (c.speed > maestro::max_14_bit) {
    throw std::invalid_argument("maestro speed: " + std::to_string(c.speed) + " above 16383");
  }
  if (c.acceleration > maestro::max_acceleration) {
    throw std::invalid_argument("maestro acceleration: " + std::to_string(c.acceleration) +
                                " above 255");
  }
  if (c.min_target.stops_pulses() || c.min_target.value() > c.max_target.value()) {
    throw std::invalid_argument("maestro target limits: need 0 < min_target <= max_target");
  }
  if (c.error_poll_period.count() <= 0 || c.reply_timeout.count() <= 0) {
    throw std::invalid_argument("maestro error_poll_period and reply_timeout must be positive");
  }
}

MaestroLinkConfig read_maestro_link_config(const YamlMap& section) {
  MaestroLinkConfig c;
  if (section.has("model")) {
    const std::string model = section.get<std::string>("model");
    if (model == "micro_maestro_6") {
      c.model = MaestroModel::micro_maestro_6;
    } else if (model == "mini_maestro_12") {
      c.model = MaestroModel::mini_maestro_12;
    } else if (model == "mini_maestro_18") {
      c.model = MaestroModel::mini_maestro_18;
    } else if (model == "mini_maestro_24") {
      c.model = MaestroModel::mini_maestro_24;
    } else {
      section.fail("model", "unknown Maestro '" + model +
                                "' (micro_maestro_6, mini_maestro_12, mini_maestro_18, "
                                "mini_maestro_24)");
    }
  }
  const auto channels = static_cast<double>(channel_count(c.model));
  auto integer = [&](std::string_view key, double lo, double hi, auto fallback) {
    if (!section.has(key)) return fallback;
    const double v = section.in_range(key, lo, hi);
    if (v != std::floor(v)) section.fail(key, "must be a whole number");
    return static_cast<decltype(fallback)>(v);
  };
  c.first_channel = integer("first_channel", 0.0, channels - 1.0, c.first_channel);
  c.servo_count = integer("servo_count", 1.0, channels - c.first_channel, c.servo_count);
  if (section.has("pololu_device_number")) {
    c.addressing = maestro::Addressing::pololu_protocol(
        integer("pololu_device_number", 0.0, 127.0, std::uint8_t{0}));
  }
  c.speed = integer("speed_qus_per_10ms", 0.0, maestro::max_14_bit, c.speed);
  c.acceleration =
      integer("acceleration_qus_per_10ms_per_80ms", 0.0, maestro::max_acceleration, c.acceleration);
  auto pulse = [&](std::string_view key, maestro::Target fallback) {
    if (!section.has(key)) return fallback;
    return maestro::Target::pulse_us(section.in_range(key, 0.25, 4095.75));
  };
  c.min_target = pulse("min_pulse_us", c.min_target);
  c.max_target = pulse("max_pulse_us", c.max_target);
  if (c.min_target.value() > c.max_target.value()) {
    section.fail("max_pulse_us", "must not be below min_pulse_us");
  }
  c.read_replies = section.get_or<bool>("read_replies", c.read_replies);
  auto seconds = [&](std::string_view key, std::chrono::milliseconds fallback) {
    if (!section.has(key)) return fallback;
    return std::chrono::milliseconds(
        static_cast<std::chrono::milliseconds::rep>(section.in_range(key, 0.001, 60.0) * 1000.0));
  };
  c.error_poll_period = seconds("error_poll_period_s", c.error_poll_period);
  c.reply_timeout = seconds("reply_timeout_s", c.reply_timeout);
  section.finish();
  return c;
}

MaestroLink::MaestroLink(SerialPort& port, MaestroLinkConfig config)
    : port_(port), config_(std::move(config)) {
  validate(config_);
  config_.channels = servo_channels(config_);
  config_.first_channel = config_.channels.front();
  config_.servo_count = config_.channels.size();
}

WriteResult MaestroLink::write(std::span<const std::uint8_t> bytes, SteadyClock::time_point now) {
  port_.service(now);
  send_startup_if_new_connection();
  return port_.write_frame(bytes);
}

void MaestroLink::send_startup_if_new_connection() {
  const std::uint64_t connects = port_.counters().connects;
  if (port_.state() != LinkState::connected || startup_for_connect_ == connects) return;
  // A new connection: any reply we were waiting for went with the old one.
  waiting_for_ = Query::none;
  reply_bytes_ = 0;
  StartupBatch batch;
  for (const std::uint8_t ch : config_.channels) {
    batch.add(maestro::set_speed(ch, config_.speed, config_.addressing));
    batch.add(maestro::set_acceleration(ch, config_.acceleration, config_.addressing));
  }
  // Retried on the next call if it could not be written whole.
  if (port_.write_frame(batch.view()) != WriteResult::dropped) {
    startup_for_connect_ = connects;
    ++counters_.startups_sent;
  }
}

WriteResult MaestroLink::send_targets(std::span<const maestro::Target> targets,
                                      SteadyClock::time_point now) {
  const std::vector<std::uint8_t>& channels = config_.channels;
  bool ok = targets.size() == channels.size();
  for (const maestro::Target t : targets) {
    ok = ok && t.value() >= config_.min_target.value() && t.value() <= config_.max_target.value();
  }
  if (!ok) {
    ++counters_.frames_rejected;
    return WriteResult::dropped;
  }
  SetTargetBatch batch;
  if (has_set_multiple_targets(config_.model)) {
    // One Set Multiple Targets per run of servos on consecutive channels.
    for (std::size_t first = 0; first < targets.size();) {
      std::size_t n = 1;
      while (first + n < targets.size() && channels[first + n] == channels[first] + n) ++n;
      batch.add(maestro::set_multiple_targets(channels[first], targets.subspan(first, n),
                                              config_.addressing));
      first += n;
    }
    return write(batch.view(), now);
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    batch.add(maestro::set_target(channels[i], targets[i], config_.addressing));
  }
  return write(batch.view(), now);
}

WriteResult MaestroLink::release_servos(SteadyClock::time_point now) {
  SetTargetBatch batch;
  for (const std::uint8_t ch : config_.channels) {
    batch.add(maestro::set_target(ch, maestro::Target::stop_pulses(), config_.addressing));
  }
  return write(batch.view(), now);
}

WriteResult MaestroLink::go_home(SteadyClock::time_point now) {
  return write(maestro::go_home(config_.addressing).view(), now);
}

bool MaestroLink::ask(Query query, std::span<const std::uint8_t> frame, std::uint8_t channel,
                      SteadyClock::time_point now) {
  if (!config_.read_replies || waiting_for_ != Query::none) return false;
  // A pending query still goes out whole before anything else, so its reply will come.
  if (write(frame, now) == WriteResult::dropped) return false;
  waiting_for_ = query;
  query_channel_ = channel;
  reply_bytes_ = 0;
  reply_deadline_ = now + config_.reply_timeout;
  return true;
}

bool MaestroLink::request_position(std::uint8_t channel, SteadyClock::time_point now) {
  if (channel >= maestro::max_channels) return false;
  return ask(Query::position, maestro::get_position(channel, config_.addressing).view(), channel,
             now);
}

void MaestroLink::collect_replies(SteadyClock::time_point now) {
  std::array<std::uint8_t, 64> buf{};
  for (;;) {
    const std::size_t n = port_.read(buf, std::chrono::milliseconds(0));
    if (n == 0) break;
    for (std::size_t i = 0; i < n; ++i) {
      if (waiting_for_ == Query::none) {
        ++counters_.unexpected_bytes;
        continue;
      }
      reply_[reply_bytes_++] = buf[i];
      if (reply_bytes_ < maestro::reply_size) continue;
      if (waiting_for_ == Query::errors) {
        last_errors_ = maestro::parse_errors(reply_);
        errors_seen_.bits = static_cast<std::uint16_t>(errors_seen_.bits | last_errors_.bits);
        ++counters_.error_replies;
        if (last_errors_.any()) ++counters_.error_reports;
      } else {
        positions_[query_channel_] = maestro::parse_position(reply_);
        ++counters_.position_replies;
      }
      waiting_for_ = Query::none;
      reply_bytes_ = 0;
    }
  }
  if (waiting_for_ != Query::none && now >= reply_deadline_) {
    ++counters_.missing_replies;
    waiting_for_ = Query::none;
    reply_bytes_ = 0;
  }
}

void MaestroLink::service(SteadyClock::time_point now) {
  port_.service(now);
  send_startup_if_new_connection();
  if (port_.state() != LinkState::connected) {
    waiting_for_ = Query::none;
    reply_bytes_ = 0;
    return;
  }
  collect_replies(now);
  if (config_.read_replies && waiting_for_ == Query::none && now >= next_error_poll_) {
    if (ask(Query::errors, maestro::get_errors(config_.addressing).view(), 0, now)) {
      next_error_poll_ = now + config_.error_poll_period;
    }
  }
}

std::optional<std::uint16_t> MaestroLink::position(std::uint8_t channel) const {
  if (channel >= maestro::max_channels) return std::nullopt;
  return positions_[channel];
}

}  // namespace aw::comms
