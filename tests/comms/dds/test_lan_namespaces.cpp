// Two hosts of a simulator LAN, made by this test: network namespaces A and B joined by a
// veth pair with addresses 10.231.0.1/24 and 10.231.0.2/24 that exist only inside them.
// `aeroworks run --dds` runs in B and `aeroworks monitor` in A, both with
// --dds-config data/dds/lan.xml and AW_DDS_INTERFACE naming their end of the veth pair
// (the one substitution lan.xml needs), and must find each other by its SPDP multicast
// discovery. Nothing touches the host's own interfaces; the namespaces (and with them the
// veth pair) are deleted afterwards.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "tests/comms/dds/dds_test_support.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using namespace std::chrono_literals;

namespace {

bool sh(const std::string& command) {
  return std::system((command + " 2>/dev/null").c_str()) == 0;
}

// Namespaces A and B with the veth pair; deleted on destruction.
class TwoHosts {
 public:
  TwoHosts()
      : a_("aw-lan-a-" + std::to_string(getpid())), b_("aw-lan-b-" + std::to_string(getpid())) {
    ok_ = sh("ip netns add " + a_) && sh("ip netns add " + b_);
    ok_ = ok_ && sh("ip -n " + a_ + " link add veth-a type veth peer name veth-b netns " + b_) &&
          sh("ip -n " + a_ + " addr add 10.231.0.1/24 dev veth-a") &&
          sh("ip -n " + b_ + " addr add 10.231.0.2/24 dev veth-b") &&
          sh("ip -n " + a_ + " link set veth-a up") && sh("ip -n " + b_ + " link set veth-b up") &&
          sh("ip -n " + a_ + " link set lo up") && sh("ip -n " + b_ + " link set lo up");
  }
  TwoHosts(const TwoHosts&) = delete;
  TwoHosts& operator=(const TwoHosts&) = delete;
  ~TwoHosts() {
    (void)sh("ip netns del " + a_);
    (void)sh("ip netns del " + b_);
  }
  bool ok() const { return ok_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  std::string a_, b_;
  bool ok_ = false;
};

std::string dds_xml(const std::string& name) {
  return std::string(AW_SOURCE_DIR) + "/data/dds/" + name;
}

// `ip netns exec NS env [CYCLONEDDS_URI=data/dds/XML] AW_DDS_INTERFACE=IF command...`;
// xml empty: the command names its configuration itself (--dds-config).
std::vector<std::string> in_namespace(const std::string& ns, const std::string& interface,
                                      std::vector<std::string> command,
                                      const std::string& xml = "lan.xml") {
  std::vector<std::string> argv = {"/usr/bin/env", "ip", "netns", "exec", ns, "env"};
  if (!xml.empty()) argv.push_back("CYCLONEDDS_URI=file://" + dds_xml(xml));
  argv.push_back("AW_DDS_INTERFACE=" + interface);
  argv.insert(argv.end(), command.begin(), command.end());
  return argv;
}

}  // namespace

TEST_CASE("aeroworks run --dds and aeroworks monitor on two namespaced hosts meet with lan.xml") {
  const TwoHosts hosts;
  if (!hosts.ok()) {
    MESSAGE(
        "SKIPPED: cannot create network namespaces and a veth pair here (needs root or "
        "CAP_NET_ADMIN, and iproute2)");
    return;
  }
  const dds::DdsConfig config = t::loopback_test_config("lan");  // domain and partition only
  const std::string domain = std::to_string(config.domain_id);
  const std::string out = t::build_path("test-runs/lan-run");
  std::filesystem::remove_all(out);

  // The simulator host: the trimmed cruise at 1000 m, in real time.
  t::ChildProcess run(
      in_namespace(hosts.b(), "veth-b",
                   {t::build_path("apps/aeroworks"), "run",
                    std::string(AW_SOURCE_DIR) + "/data/scenarios/cruise.yaml", "--duration", "8",
                    "--dds", "--dds-config", dds_xml("lan.xml"), "--domain", domain, "--partition",
                    config.partition, "--out", out, "--quiet"},
                   ""));
  // The cockpit display on the other host.
  t::ChildProcess monitor(in_namespace(
      hosts.a(), "veth-a",
      {t::build_path("apps/aeroworks"), "monitor", "--dds-config", dds_xml("lan.xml"), "--domain",
       domain, "--partition", config.partition, "--count", "3", "--duration", "20"},
      ""));
  const auto code = monitor.wait_exit(25s);
  INFO("monitor output: " << monitor.output());
  CHECK(code == 0);
  // What it prints is the run's aircraft: the cruise altitude, 1000 m within the
  // scenario's own +/-5 m.
  std::istringstream lines(monitor.output());
  int heard = 0;
  for (std::string line; std::getline(lines, line);) {
    double t_s = 0, alt_m = 0;
    if (std::sscanf(line.c_str(), "t %lf s alt %lf m", &t_s, &alt_m) != 2) continue;
    CHECK(alt_m > 995.0);
    CHECK(alt_m < 1005.0);
    ++heard;
  }
  CHECK(heard == 3);
  CHECK(run.wait_exit(30s) == 0);
}

TEST_CASE("a publisher on loopback.xml is not heard from the other namespaced host") {
  const TwoHosts hosts;
  if (!hosts.ok()) {
    MESSAGE("SKIPPED: cannot create network namespaces and a veth pair here");
    return;
  }
  const dds::DdsConfig config = t::loopback_test_config("lan-loopback");
  const std::string domain = std::to_string(config.domain_id);
  // The same two hosts, but the publisher keeps to its loopback interface.
  t::ChildProcess peer(
      in_namespace(hosts.b(), "veth-b",
                   {t::build_path("tests/comms/dds/aw_dds_peer"), "--domain", domain, "--partition",
                    config.partition, "--rate-hz", "40", "--duration-s", "0"},
                   "loopback.xml"));
  REQUIRE(peer.wait_for_line("ready", 5s));
  t::ChildProcess monitor(
      in_namespace(hosts.a(), "veth-a",
                   {t::build_path("apps/aeroworks"), "monitor", "--domain", domain, "--partition",
                    config.partition, "--duration", "3"}));
  CHECK(monitor.wait_exit(10s) == 3);
}
