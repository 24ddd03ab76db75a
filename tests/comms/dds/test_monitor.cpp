// `aeroworks monitor` against a publisher in another process, both on loopback.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/comms/dds/dds_test_support.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using namespace std::chrono_literals;

namespace {

std::vector<std::string> monitor_command(const dds::DdsConfig& c, std::vector<std::string> extra) {
  std::vector<std::string> argv = {t::build_path("apps/aeroworks"), "monitor",     "--domain",
                                   std::to_string(c.domain_id),     "--partition", c.partition};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// The monitor's network comes from CYCLONEDDS_URI when set: point it at loopback.xml.
std::vector<std::pair<std::string, std::string>> loopback_env() {
  return {{"CYCLONEDDS_URI", dds::loopback_config()}};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("aeroworks monitor prints live lines and records every topic of another process") {
  const dds::DdsConfig config = t::loopback_test_config("monitor");
  const std::filesystem::path csv =
      std::filesystem::temp_directory_path() / ("aw-monitor-" + std::to_string(getpid()) + ".csv");
  t::ChildProcess peer(t::peer_command(config, {"--rate-hz", "40", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));

  t::ChildProcess monitor(
      monitor_command(config, {"--count", "3", "--duration", "10", "--record", csv.string()}),
      loopback_env());
  REQUIRE(monitor.wait_exit(15s) == 0);
  const auto lines = lines_of(monitor.output());
  REQUIRE(lines.size() == 3);
  for (const std::string& l : lines) {
    CHECK(l.rfind("t ", 0) == 0);
    CHECK(l.find(" m/s") != std::string::npos);
    CHECK(l.find("| pose") != std::string::npos);
    // The peer's SimStatus: COM connected, out of range, paused.
    CHECK(l.find("COM OUT OF RANGE PAUSE") != std::string::npos);
  }

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header == "receive_time_s,source_unix_time_s,topic,field,value");
  std::map<std::string, int> rows_per_topic;
  int altitudes = 0;
  for (std::string row; std::getline(in, row);) {
    std::istringstream cells(row);
    std::string receive, source, topic, field, value;
    std::getline(cells, receive, ',');
    std::getline(cells, source, ',');
    std::getline(cells, topic, ',');
    std::getline(cells, field, ',');
    std::getline(cells, value, ',');
    ++rows_per_topic[topic];
    if (topic == "AircraftState" && field == "altitude_m") {
      // Sample k carries k + 2/64 in its third number (sample_values.hpp).
      const double v = std::stod(value);
      CHECK(v - std::floor(v) == doctest::Approx(2.0 / 64.0).epsilon(1e-12));
      ++altitudes;
    }
  }
  CHECK(altitudes > 0);
  for (const char* topic : {"AircraftState", "MotionCue", "PlatformState", "SimStatus",
                            "ControlInput", "MotionInput"}) {
    CAPTURE(topic);
    CHECK(rows_per_topic[topic] > 0);
  }
  std::filesystem::remove(csv);
}

TEST_CASE("aeroworks monitor exits non-zero when nothing is heard") {
  const dds::DdsConfig config = t::loopback_test_config("monitor-silence");
  t::ChildProcess monitor(monitor_command(config, {"--duration", "0.5"}), loopback_env());
  CHECK(monitor.wait_exit(10s) == 3);
  CHECK(monitor.output().empty());
}
