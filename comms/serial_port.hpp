// A POSIX serial port for the servo controller (thesis 8.5.3: the Maestro's virtual COM
// port over USB), with the link state that drives the COM indicator (thesis 8.5.5).
//
// The line is raw 8N1: cfmakeraw (no echo, no canonical mode, no CR/LF translation, no
// XON/XOFF, no signal characters), CS8, parity off, one stop bit (CSTOPB cleared),
// CLOCAL | CREAD, no hardware flow control, VMIN = VTIME = 0. The baud rate is set but a
// USB CDC device such as the Maestro ignores it.
//
// Frames are written whole or not at all from the caller's point of view: a frame is
// counted sent once its last byte is in the driver, dropped when it cannot be (the device
// is gone, or not one byte fits within the bounded wait). If only part of a frame fits,
// the rest is kept and finished before any later frame, so the controller never sees a
// frame cut by another, and no byte is written twice. Every frame given to write_frame
// ends up counted exactly once, as sent or as dropped.
//
// A device that is there but takes nothing (a peer that stopped reading, a full USB
// buffer): the first frame that finds no room within write_wait marks the port stalled,
// and until a frame's last byte goes out again (or service() finds room) no write waits
// at all. A stalled link so costs its caller one write_wait, and then drops frames at
// once instead of a wait each.
//
// A vanished device (EIO, POLLHUP/POLLERR, a failed write) closes the port and counts a
// disconnect; service() reopens the same path with exponential back-off.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/yaml_reader.hpp"

namespace aw::comms {

// A file descriptor that closes itself: move-only.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.release()) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { reset(); }

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void reset();

 private:
  int fd_ = -1;
};

using SteadyClock = std::chrono::steady_clock;

struct SerialConfig {
  std::string device;  // e.g. /dev/ttyACM0, or a stable /dev/serial/by-id/... link
  int baud = 115200;   // one of the standard rates 1200..4000000
  std::chrono::milliseconds write_wait{5};         // longest wait for room for one frame
  std::chrono::milliseconds reconnect_first{100};  // first retry after a loss
  std::chrono::milliseconds reconnect_max{2000};   // back-off ceiling
};

// Throws std::invalid_argument naming the field for an empty device, an unsupported baud
// rate or non-positive times.
void validate(const SerialConfig& config);

// Reads a `serial:` section: device, baud (optional), write_wait_ms, reconnect_first_ms,
// reconnect_max_ms (optional, defaults above). Throws aw::YamlError naming file, line and
// key.
SerialConfig read_serial_config(const YamlMap& section);

// The COM indicator: connected (green), disconnected (closed by the program), or
// reconnecting (the device is missing or was lost; retrying with back-off).
enum class LinkState { connected, disconnected, reconnecting };
const char* to_string(LinkState state);

struct LinkCounters {
  std::uint64_t frames_sent = 0;     // every byte written, once
  std::uint64_t frames_dropped = 0;  // not written (device gone, or output stayed full)
  std::uint64_t disconnects = 0;     // connected -> lost
  std::uint64_t connects = 0;        // successful opens, first one included
  std::uint64_t bytes_received = 0;
  std::uint64_t stalls = 0;  // times the output stayed full through a whole write_wait
};

enum class WriteResult { sent, pending, dropped };

// Delay before reconnect attempt number `attempt` (0 = first): first * 2^attempt, capped.
std::chrono::milliseconds reconnect_delay(unsigned attempt, std::chrono::milliseconds first,
                                          std::chrono::milliseconds max);

class SerialPort {
 public:
  // Validates the config and tries to open the device once; when that fails the port
  // starts in `reconnecting` and service() retries.
  explicit SerialPort(SerialConfig config, SteadyClock::time_point now = SteadyClock::now());

  // Writes one frame (see the header comment). `pending` means the frame's head is in the
  // driver and its tail will go first on the next write or service(); it then counts as
  // sent. A frame given while a tail is still pending and cannot be finished is dropped.
  WriteResult write_frame(std::span<const std::uint8_t> frame);

  // Reads what has arrived, waiting at most `wait` for the first byte. Returns the number
  // of bytes stored (0 when nothing came or the port is not connected).
  std::size_t read(std::span<std::uint8_t> into, std::chrono::milliseconds wait);

  // Finishes a pending frame tail (or, stalled with none, sees whether the output has room
  // again), notices a hang-up while idle, and reopens the device when the back-off delay
  // has passed. Call once per frame.
  void service(SteadyClock::time_point now = SteadyClock::now());

  // Closes the port on purpose: state `disconnected`, no reconnect until open().
  void close();
  // Reopens after close(): tries now, then retries as after a loss.
  void open(SteadyClock::time_point now = SteadyClock::now());

  LinkState state() const { return state_; }
  const LinkCounters& counters() const { return counters_; }
  bool has_pending_tail() const { return pending_offset_ < pending_.size(); }
  // The output stayed full through a whole write_wait and has not drained since: until it
  // does, writes wait for no room, so a device that takes nothing costs the caller one
  // write_wait, not one a frame.
  bool stalled() const { return stalled_; }
  // Why the last open or transfer failed ("open /dev/ttyACM0: No such file or directory").
  const std::string& last_error() const { return last_error_; }
  const SerialConfig& config() const { return config_; }

 private:
  bool try_open(SteadyClock::time_point now);
  void lose(const std::string& why, SteadyClock::time_point now);
  bool flush_pending(SteadyClock::time_point deadline);
  void mark_stalled();
  bool hung_up();

  SerialConfig config_;
  FileDescriptor fd_;
  LinkState state_ = LinkState::disconnected;
  LinkCounters counters_;
  std::string last_error_;
  std::vector<std::uint8_t> pending_;  // the frame being written
  std::size_t pending_offset_ = 0;     // bytes of pending_ already written
  bool stalled_ = false;
  unsigned reconnect_attempt_ = 0;
  SteadyClock::time_point next_attempt_{};
};

}  // namespace aw::comms
