// A pseudo-terminal standing in for the Maestro's USB serial port: the port under test
// opens the slave side (through a symlink, as udev gives /dev/serial/by-id/...), the test
// reads and writes the master side. termios calls on the master act on the slave.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "comms/serial_port.hpp"

namespace aw::test {

class PtyPeer {
 public:
  PtyPeer() : master_(::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC)) {
    if (!master_.valid()) throw std::runtime_error("posix_openpt failed");
    if (::grantpt(master_.get()) != 0 || ::unlockpt(master_.get()) != 0) {
      throw std::runtime_error("grantpt/unlockpt failed");
    }
    char name[128] = {};
    if (::ptsname_r(master_.get(), name, sizeof name) != 0) {
      throw std::runtime_error("ptsname_r failed");
    }
    slave_path_ = name;
  }

  int master() const { return master_.get(); }
  const std::string& slave_path() const { return slave_path_; }
  // The peer vanishes, as a Maestro does when its USB cable is pulled.
  void close() { master_.reset(); }

  // Everything the slave side has sent, reading until nothing arrives for `quiet`.
  std::vector<std::uint8_t> read_all(
      std::chrono::milliseconds quiet = std::chrono::milliseconds(50)) {
    std::vector<std::uint8_t> out;
    std::uint8_t buf[4096];
    for (;;) {
      pollfd p{master_.get(), POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(quiet.count())) <= 0 || (p.revents & POLLIN) == 0) break;
      const ssize_t n = ::read(master_.get(), buf, sizeof buf);
      if (n <= 0) break;
      out.insert(out.end(), buf, buf + n);
    }
    return out;
  }

  // Reads until at least n bytes came (the pty hands bytes over asynchronously, later
  // under load) or `limit` passed, then whatever follows within a short quiet time.
  std::vector<std::uint8_t> read_at_least(
      std::size_t n, std::chrono::milliseconds limit = std::chrono::seconds(3)) {
    const auto give_up = std::chrono::steady_clock::now() + limit;
    std::vector<std::uint8_t> out;
    while (out.size() < n && std::chrono::steady_clock::now() < give_up) {
      const auto chunk = read_all(std::chrono::milliseconds(10));
      out.insert(out.end(), chunk.begin(), chunk.end());
    }
    const auto rest = read_all(std::chrono::milliseconds(20));
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }

  void write(const std::vector<std::uint8_t>& bytes) {
    if (::write(master_.get(), bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) {
      throw std::runtime_error("write to pty master failed");
    }
  }

 private:
  comms::FileDescriptor master_;
  std::string slave_path_;
};

// A private directory with a symlink standing for the device path the port opens.
class DeviceLink {
 public:
  DeviceLink() {
    std::string templ = (std::filesystem::temp_directory_path() / "aw-serial-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = templ;
    path_ = dir_ / "maestro";
  }
  ~DeviceLink() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  DeviceLink(const DeviceLink&) = delete;
  DeviceLink& operator=(const DeviceLink&) = delete;

  // Points the device path at a pty slave, replacing the old link atomically.
  void point_at(const std::string& target) {
    const std::filesystem::path tmp = dir_ / "maestro.new";
    std::filesystem::remove(tmp);
    std::filesystem::create_symlink(target, tmp);
    std::filesystem::rename(tmp, path_);
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

}  // namespace aw::test
