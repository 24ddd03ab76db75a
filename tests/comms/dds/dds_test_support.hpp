// What the DDS tests share: a configuration that keeps each test on the loopback
// interface (data/dds/loopback.xml, never Cyclone's default) in a partition of its own, and
// the command line of the peer process using the same domain and partition.
#pragma once

#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "comms/dds/participant.hpp"
#include "tests/comms/dds/child_process.hpp"

namespace aw::comms::dds::testing {

// Domain ids 100..199 by process id, partitions by process id and test name: tests running
// at the same time on this host never see each other's samples.
inline DdsConfig loopback_test_config(const std::string& test_name) {
  DdsConfig c;
  c.domain_id = static_cast<dds_domainid_t>(100 + getpid() % 100);
  c.partition = "aw-test-" + std::to_string(getpid()) + "-" + test_name;
  c.cyclone_config = loopback_config();
  return c;
}

inline std::vector<std::string> peer_command(const DdsConfig& c, std::vector<std::string> extra) {
  std::vector<std::string> argv = {build_path("tests/comms/dds/aw_dds_peer"),
                                   "--domain",
                                   std::to_string(c.domain_id),
                                   "--partition",
                                   c.partition,
                                   "--config",
                                   c.cyclone_config};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// Polls `done` every millisecond until it holds or the timeout passes; returns the time it
// took, or the timeout when it never held.
template <class Predicate>
std::chrono::duration<double> time_until(Predicate done, std::chrono::duration<double> timeout) {
  const auto start = std::chrono::steady_clock::now();
  while (!done()) {
    if (std::chrono::steady_clock::now() - start > timeout) return timeout;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::chrono::steady_clock::now() - start;
}

}  // namespace aw::comms::dds::testing
