#include "comms/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace aw::comms {
namespace {

// A failed POSIX call as text: "tcsetattr /dev/ttyACM0: Input/output error".
std::string posix_error(const char* call, const std::string& device, int error) {
  return std::string(call) + " " + device + ": " + std::strerror(error);
}

// One check for every POSIX call that returns -1 and sets errno. Returns false (with the
// reason in `why`) instead of throwing: a missing device is an expected state here.
bool check(int rc, const char* call, const std::string& device, std::string& why) {
  if (rc != -1) return true;
  why = posix_error(call, device, errno);
  return false;
}

struct BaudRate {
  int bits_per_s;
  speed_t code;
};

constexpr BaudRate baud_rates[] = {
    {1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},
    {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},
    {921600, B921600},   {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
    {3000000, B3000000}, {4000000, B4000000},
};

const BaudRate* find_baud(int bits_per_s) {
  for (const BaudRate& b : baud_rates) {
    if (b.bits_per_s == bits_per_s) return &b;
  }
  return nullptr;
}

// Raw 8N1, as in the header comment. Returns false with the reason on failure, including
// when the driver silently kept a setting we asked it to change.
bool configure_raw_8n1(int fd, int baud, const std::string& device, std::string& why) {
  termios tio{};
  if (!check(::tcgetattr(fd, &tio), "tcgetattr", device, why)) return false;
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD | CS8;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = find_baud(baud)->code;
  if (!check(::cfsetispeed(&tio, speed), "cfsetispeed", device, why)) return false;
  if (!check(::cfsetospeed(&tio, speed), "cfsetospeed", device, why)) return false;
  if (!check(::tcsetattr(fd, TCSANOW, &tio), "tcsetattr", device, why)) return false;
  // tcsetattr succeeds if any one change took effect: read the settings back.
  termios now{};
  if (!check(::tcgetattr(fd, &now), "tcgetattr", device, why)) return false;
  const bool raw = (now.c_cflag & CSIZE) == CS8 && (now.c_cflag & (CSTOPB | PARENB)) == 0 &&
                   (now.c_oflag & OPOST) == 0 && (now.c_lflag & (ECHO | ICANON | ISIG)) == 0 &&
                   (now.c_iflag & (IXON | ICRNL | INLCR | ISTRIP)) == 0;
  if (!raw) {
    why = "tcsetattr " + device + ": the driver did not accept raw 8N1";
    return false;
  }
  return true;
}

int poll_one(int fd, short events, std::chrono::milliseconds wait, short& revents) {
  pollfd p{fd, events, 0};
  const int timeout_ms =
      static_cast<int>(std::max<std::chrono::milliseconds::rep>(wait.count(), 0));
  int rc = 0;
  do {
    rc = ::poll(&p, 1, timeout_ms);
  } while (rc == -1 && errno == EINTR);
  revents = p.revents;
  return rc;
}

constexpr short hang_up_events = POLLHUP | POLLERR | POLLNVAL;

}  // namespace

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = other.release();
  }
  return *this;
}

int FileDescriptor::release() {
  return std::exchange(fd_, -1);
}

void FileDescriptor::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void validate(const SerialConfig& config) {
  if (config.device.empty()) throw std::invalid_argument("serial device: no path given");
  if (find_baud(config.baud) == nullptr) {
    throw std::invalid_argument("serial baud: " + std::to_string(config.baud) +
                                " is not a standard rate (1200 .. 4000000)");
  }
  if (config.write_wait.count() < 0) {
    throw std::invalid_argument("serial write_wait: must not be negative");
  }
  if (config.reconnect_first.count() <= 0 || config.reconnect_max < config.reconnect_first) {
    throw std::invalid_argument("serial reconnect: need 0 < reconnect_first <= reconnect_max");
  }
}

SerialConfig read_serial_config(const YamlMap& section) {
  SerialConfig c;
  c.device = section.get<std::string>("device");
  if (c.device.empty()) section.fail("device", "needs a device path");
  c.baud = section.get_or<int>("baud", c.baud);
  if (find_baud(c.baud) == nullptr) {
    section.fail("baud", "not a standard rate (1200 .. 4000000): " + std::to_string(c.baud));
  }
  auto millis = [&](std::string_view key, std::chrono::milliseconds fallback, double lo) {
    if (!section.has(key)) return fallback;
    return std::chrono::milliseconds(
        static_cast<std::chrono::milliseconds::rep>(section.in_range(key, lo, 60000.0)));
  };
  c.write_wait = millis("write_wait_ms", c.write_wait, 0.0);
  c.reconnect_first = millis("reconnect_first_ms", c.reconnect_first, 1.0);
  c.reconnect_max = millis("reconnect_max_ms", c.reconnect_max, 1.0);
  if (c.reconnect_max < c.reconnect_first) {
    section.fail("reconnect_max_ms", "must not be below reconnect_first_ms");
  }
  section.finish();
  return c;
}

const char* to_string(LinkState state) {
  switch (state) {
    case LinkState::connected: return "connected";
    case LinkState::disconnected: return "disconnected";
    case LinkState::reconnecting: return "reconnecting";
  }
  return "unknown";
}

std::chrono::milliseconds reconnect_delay(unsigned attempt, std::chrono::milliseconds first,
                                          std::chrono::milliseconds max) {
  std::chrono::milliseconds delay = first;
  for (unsigned i = 0; i < attempt && delay < max; ++i) delay *= 2;
  return std::min(delay, max);
}

SerialPort::SerialPort(SerialConfig config, SteadyClock::time_point now)
    : config_(std::move(config)) {
  validate(config_);
  pending_.reserve(256);
  open(now);
}

void SerialPort::open(SteadyClock::time_point now) {
  if (state_ == LinkState::connected) return;
  reconnect_attempt_ = 0;
  state_ = LinkState::reconnecting;
  try_open(now);
}

void SerialPort::close() {
  fd_.reset();
  if (has_pending_tail()) ++counters_.frames_dropped;
  pending_.clear();
  pending_offset_ = 0;
  stalled_ = false;
  state_ = LinkState::disconnected;
}

bool SerialPort::try_open(SteadyClock::time_point now) {
  std::string why;
  FileDescriptor fd(::open(config_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  bool ok = check(fd.get(), "open", config_.device, why);
  // Exclusive use: a second program opening the Maestro would interleave its frames.
  ok = ok && check(::ioctl(fd.get(), TIOCEXCL), "ioctl(TIOCEXCL)", config_.device, why);
  ok = ok && configure_raw_8n1(fd.get(), config_.baud, config_.device, why);
  // Drop bytes left from before, such as half a reply to a query of the last connection.
  ok = ok && check(::tcflush(fd.get(), TCIOFLUSH), "tcflush", config_.device, why);
  if (!ok) {
    last_error_ = why;
    next_attempt_ =
        now + reconnect_delay(reconnect_attempt_++, config_.reconnect_first, config_.reconnect_max);
    return false;
  }
  fd_ = std::move(fd);
  stalled_ = false;
  state_ = LinkState::connected;
  reconnect_attempt_ = 0;
  ++counters_.connects;
  return true;
}

void SerialPort::lose(const std::string& why, SteadyClock::time_point now) {
  last_error_ = why;
  fd_.reset();
  // Half a frame went to a device that is gone: that frame did not arrive.
  if (has_pending_tail()) ++counters_.frames_dropped;
  pending_.clear();
  pending_offset_ = 0;
  stalled_ = false;
  if (state_ == LinkState::connected) ++counters_.disconnects;
  state_ = LinkState::reconnecting;
  reconnect_attempt_ = 0;
  next_attempt_ =
      now + reconnect_delay(reconnect_attempt_++, config_.reconnect_first, config_.reconnect_max);
}

bool SerialPort::flush_pending(SteadyClock::time_point deadline) {
  while (has_pending_tail()) {
    const ssize_t n =
        ::write(fd_.get(), pending_.data() + pending_offset_, pending_.size() - pending_offset_);
    if (n > 0) {
      pending_offset_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n == -1 && errno == EINTR) continue;
    if (n == -1 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - SteadyClock::now());
      if (left.count() <= 0) return false;
      short revents = 0;
      if (poll_one(fd_.get(), POLLOUT, left, revents) == 0) return false;
      if ((revents & hang_up_events) != 0) {
        lose("poll " + config_.device + ": device hung up", SteadyClock::now());
        return false;
      }
      continue;
    }
    lose(posix_error("write", config_.device, n == -1 ? errno : EIO), SteadyClock::now());
    return false;
  }
  pending_.clear();
  pending_offset_ = 0;
  stalled_ = false;  // the output took everything: it drains
  ++counters_.frames_sent;
  return true;
}

void SerialPort::mark_stalled() {
  if (!stalled_) ++counters_.stalls;
  stalled_ = true;
}

WriteResult SerialPort::write_frame(std::span<const std::uint8_t> frame) {
  if (state_ != LinkState::connected || frame.empty()) {
    ++counters_.frames_dropped;
    return WriteResult::dropped;
  }
  // One wait for both the older frame's tail and this one; none while the output stays
  // full from an earlier frame.
  const auto deadline =
      SteadyClock::now() + (stalled_ ? std::chrono::milliseconds(0) : config_.write_wait);
  if (has_pending_tail() && !flush_pending(deadline)) {
    if (state_ == LinkState::connected) mark_stalled();
    ++counters_.frames_dropped;  // the older frame keeps its place; this one cannot follow
    return WriteResult::dropped;
  }
  pending_.assign(frame.begin(), frame.end());
  pending_offset_ = 0;
  if (flush_pending(deadline)) return WriteResult::sent;
  if (!has_pending_tail()) return WriteResult::dropped;  // lost the device, counted by lose()
  mark_stalled();
  if (pending_offset_ == 0) {
    // Not one byte fitted: drop this frame whole rather than send it late.
    pending_.clear();
    ++counters_.frames_dropped;
    return WriteResult::dropped;
  }
  return WriteResult::pending;
}

std::size_t SerialPort::read(std::span<std::uint8_t> into, std::chrono::milliseconds wait) {
  if (state_ != LinkState::connected || into.empty()) return 0;
  short revents = 0;
  if (poll_one(fd_.get(), POLLIN, wait, revents) <= 0) return 0;
  if ((revents & POLLIN) != 0) {
    ssize_t n = 0;
    do {
      n = ::read(fd_.get(), into.data(), into.size());
    } while (n == -1 && errno == EINTR);
    if (n > 0) {
      counters_.bytes_received += static_cast<std::uint64_t>(n);
      return static_cast<std::size_t>(n);
    }
    if (n == -1 && (errno == EAGAIN || errno == EWOULDBLOCK)) return 0;
    // Readable but no byte (end of file) or an error: the device went away.
    lose(n == 0 ? "read " + config_.device + ": device hung up"
                : posix_error("read", config_.device, errno),
         SteadyClock::now());
    return 0;
  }
  if ((revents & hang_up_events) != 0) {
    lose("poll " + config_.device + ": device hung up", SteadyClock::now());
  }
  return 0;
}

bool SerialPort::hung_up() {
  short revents = 0;
  return poll_one(fd_.get(), 0, std::chrono::milliseconds(0), revents) > 0 &&
         (revents & hang_up_events) != 0;
}

void SerialPort::service(SteadyClock::time_point now) {
  if (state_ == LinkState::connected) {
    if (has_pending_tail()) {
      flush_pending(SteadyClock::now());
    } else if (stalled_) {
      // Nothing left to finish: the stall ends when the output has room again.
      short revents = 0;
      if (poll_one(fd_.get(), POLLOUT, std::chrono::milliseconds(0), revents) > 0 &&
          (revents & POLLOUT) != 0) {
        stalled_ = false;
      }
    }
    if (state_ == LinkState::connected && hung_up()) {
      lose("poll " + config_.device + ": device hung up", now);
    }
    return;
  }
  if (state_ == LinkState::reconnecting && now >= next_attempt_) try_open(now);
}

}  // namespace aw::comms
