// `aeroworks monitor` against a publisher in another process, both on loopback.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "comms/dds/endpoint.hpp"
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

// A --record file of this test process's own in the temporary folder.
std::filesystem::path record_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("aw-monitor-" + (name.empty() ? "" : name + "-") + std::to_string(getpid()) + ".csv");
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
  const std::filesystem::path csv = record_path("");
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
  std::map<std::string, std::set<std::string>> samples_per_topic;  // by source time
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
    samples_per_topic[topic].insert(source);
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
  // Every sample: the peer writes each state topic once a frame, so each was recorded as
  // often as the aircraft's, give or take the frame the monitor joined or left in.
  const auto frames = static_cast<long>(samples_per_topic["AircraftState"].size());
  CHECK(frames > 20);
  for (const char* topic : {"MotionCue", "PlatformState"}) {
    CAPTURE(topic);
    CHECK(std::abs(static_cast<long>(samples_per_topic[topic].size()) - frames) <= 1);
  }
  std::filesystem::remove(csv);
}

TEST_CASE("aeroworks monitor exits non-zero when nothing is heard") {
  const dds::DdsConfig config = t::loopback_test_config("monitor-silence");
  t::ChildProcess monitor(monitor_command(config, {"--duration", "0.5"}), loopback_env());
  CHECK(monitor.wait_exit(10s) == 3);
  CHECK(monitor.output().empty());
}

TEST_CASE("aeroworks monitor shows a peer's escape bytes and absurd numbers as inert text") {
  const dds::DdsConfig config = t::loopback_test_config("monitor-hostile");
  const std::filesystem::path csv = record_path("hostile");
  const dds::Participant participant(config);
  const dds::Writer<AeroWorks_SimStatus> writer(participant);
  AeroWorks_SimStatus s{};
  s.time_s = 1e308;
  s.mode = AeroWorks_SIM_FAULT;
  s.frame_rate_hz = std::nan("");
  s.frame_compute_s = -std::numeric_limits<double>::infinity();
  // Sets the terminal's title (OSC ... BEL), moves to a new line, clears the screen.
  std::strncpy(s.fault_text, "\x1b]0;owned\x07\r\nX\x1b[2J", sizeof s.fault_text - 1);
  writer.write(s);  // transient-local: the monitor receives it when it joins

  t::ChildProcess monitor(
      monitor_command(config, {"--count", "1", "--duration", "10", "--record", csv.string()}),
      loopback_env());
  REQUIRE(monitor.wait_exit(15s) == 0);
  CHECK(monitor.output() == "aircraft: -- | platform: -- | --- FAULT: ?]0;owned???X?[2J\n");

  // The record stays one row of five cells per number, non-finite values spelt as such.
  std::ifstream in(csv);
  std::map<std::string, std::string> value_of;
  for (std::string row; std::getline(in, row);) {
    CHECK(std::count(row.begin(), row.end(), ',') == 4);
    const auto field_at = row.rfind(',', row.rfind(',') - 1);
    value_of[row.substr(field_at + 1, row.rfind(',') - field_at - 1)] =
        row.substr(row.rfind(',') + 1);
  }
  CHECK(value_of["time_s"] == "1e+308");
  CHECK(value_of["frame_rate_hz"] == "nan");
  CHECK(value_of["frame_compute_s"] == "-inf");
  std::filesystem::remove(csv);
}

namespace {

// Whether every line of the file has the record's five cells and the file ends on a line.
bool whole_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.empty() || text.back() != '\n') return false;
  for (const std::string& line : lines_of(text)) {
    if (std::count(line.begin(), line.end(), ',') != 4) return false;
  }
  return true;
}

// The command run by /bin/sh's `script`, which names it "$0" "$@".
std::vector<std::string> in_shell(const std::string& script, const std::vector<std::string>& argv) {
  std::vector<std::string> out = {"/bin/sh", "-c", script};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

}  // namespace

TEST_CASE("a record that cannot be written stops on its last whole row, and the monitor exits 1") {
  // A file size limit of 20 KB stands in for a full disk; the peer fills it in moments.
  const dds::DdsConfig config = t::loopback_test_config("monitor-full");
  const std::filesystem::path csv = record_path("full");
  t::ChildProcess peer(t::peer_command(config, {"--rate-hz", "100", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  t::ChildProcess monitor(
      in_shell("ulimit -f 40; exec \"$0\" \"$@\"",
               monitor_command(config, {"--duration", "2", "--record", csv.string()})),
      loopback_env());
  CHECK(monitor.wait_exit(15s) == 1);
  CHECK(lines_of(monitor.output()).size() >= 4);  // the display went on
  CHECK(std::filesystem::file_size(csv) <= 40 * 512);
  CHECK(whole_rows(csv));
  std::filesystem::remove(csv);
}

TEST_CASE("SIGTERM or SIGHUP ends the monitor by that signal, its record on whole rows") {
  const dds::DdsConfig config = t::loopback_test_config("monitor-stop");
  t::ChildProcess peer(t::peer_command(config, {"--rate-hz", "200", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  for (const int signal : {SIGTERM, SIGHUP}) {
    CAPTURE(signal);
    const std::filesystem::path csv = record_path("stop-" + std::to_string(signal));
    t::ChildProcess monitor(monitor_command(config, {"--record", csv.string()}), loopback_env());
    std::this_thread::sleep_for(1500ms);
    monitor.signal(signal);
    CHECK(monitor.wait_exit(10s) == 128 + signal);
    CHECK(std::filesystem::file_size(csv) > 10000);
    CHECK(whole_rows(csv));
    std::filesystem::remove(csv);
  }
}

TEST_CASE("a reader of the monitor's lines that goes away ends it, its record closed") {
  // `aeroworks monitor | head -2` with no --duration: the third line's write fails.
  const dds::DdsConfig config = t::loopback_test_config("monitor-pipe");
  const std::filesystem::path csv = record_path("pipe");
  t::ChildProcess peer(t::peer_command(config, {"--rate-hz", "40", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  t::ChildProcess pipeline(
      in_shell("\"$0\" \"$@\" | head -2",
               monitor_command(config, {"--rate", "20", "--record", csv.string()})),
      loopback_env());
  CHECK(pipeline.wait_exit(10s) == 0);  // the shell's status: head's
  CHECK(lines_of(pipeline.output()).size() == 2);
  CHECK(whole_rows(csv));
  std::filesystem::remove(csv);
}
