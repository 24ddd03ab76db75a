// aeroworks run as a DDS peer, end to end and on loopback only: the real executable, with
// aeroworks monitor and the test peer (tests/comms/dds/aw_dds_peer) as other processes.
// Assertions are on the run's log.csv and summary.json, and on what the monitor prints.
#include <doctest/doctest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/csv_log.hpp"
#include "tests/apps/run_log_support.hpp"
#include "tests/comms/dds/dds_test_support.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;
using aw::apps::CsvTable;
using aw::apps::read_csv;
using namespace aw::apps::testing;
using namespace std::chrono_literals;

namespace {

const std::filesystem::path source = AW_SOURCE_DIR;
const std::string loopback_xml = (source / "data/dds/loopback.xml").string();

// cruise.yaml without its expect limits, beside the run's output: an outside pilot who
// rolls the aircraft is not a failed cruise. Its file paths point back into data/.
std::filesystem::path free_cruise(const std::filesystem::path& dir) {
  return scenario_copy("cruise.yaml", dir / "free-cruise.yaml",
                       [](std::string& text) { text.erase(text.find("expect:")); });
}

// scenario: a file name in data/scenarios, or a path.
std::vector<std::string> run_command(const dds::DdsConfig& c, const std::string& scenario,
                                     const std::filesystem::path& out,
                                     std::vector<std::string> extra, bool quiet = true) {
  const std::filesystem::path file = scenario.find('/') == std::string::npos
                                         ? source / "data/scenarios" / scenario
                                         : std::filesystem::path(scenario);
  std::vector<std::string> argv = {t::build_path("apps/aeroworks"),
                                   "run",
                                   file.string(),
                                   "--dds",
                                   "--dds-config",
                                   loopback_xml,
                                   "--domain",
                                   std::to_string(c.domain_id),
                                   "--partition",
                                   c.partition,
                                   "--out",
                                   out.string()};
  if (quiet) argv.emplace_back("--quiet");
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// The rows whose column `name` satisfies `pred`, as their times.
template <class Pred>
std::vector<double> times_where(const CsvTable& log, const std::string& name, Pred pred) {
  const std::size_t ti = log.index("t_s"), ci = log.index(name);
  std::vector<double> out;
  for (const auto& r : log.rows) {
    if (pred(r[ci])) out.push_back(r[ti]);
  }
  return out;
}

// The value of `name` in the first row at or after t_s.
double at(const CsvTable& log, const std::string& name, double t_s) {
  const std::size_t ti = log.index("t_s"), ci = log.index(name);
  for (const auto& r : log.rows) {
    if (r[ti] >= t_s) return r[ci];
  }
  FAIL("no row at or after t = " << t_s);
  return 0.0;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The platform is at neutral: every axis of the commanded pose within 0.1 mm / 0.01 deg.
void check_neutral(const CsvTable& log, double t0, double t1) {
  for (const char* c : {"plat_x_m", "plat_y_m", "plat_z_m"}) {
    CAPTURE(c);
    const auto v = window(log, c, t0, t1);
    REQUIRE_FALSE(v.empty());
    CHECK(max_abs(v) < 1e-4);
  }
  for (const char* c : {"plat_roll_deg", "plat_pitch_deg", "plat_yaw_deg"}) {
    CAPTURE(c);
    CHECK(max_abs(window(log, c, t0, t1)) < 0.01);
  }
}

constexpr double holding = 1.0, lost = 2.0;  // input_health (apps/input_sources.hpp)
constexpr double washing_out = 4.0;          // motion_state (apps/motion_supervisor.hpp)

}  // namespace

TEST_CASE("aeroworks monitor sees the state of aeroworks run --dds, as its log has it") {
  const dds::DdsConfig config = t::loopback_test_config("run-monitor");
  const auto dir = out_dir("dds-monitor");
  // The take-off: brakes off at 5 s, then the airspeed grows frame by frame, so a line of
  // the monitor matches one row of the log and no other.
  t::ChildProcess run(run_command(config, "takeoff.yaml", dir, {"--duration", "9"}));
  t::ChildProcess monitor({t::build_path("apps/aeroworks"), "monitor", "--domain",
                           std::to_string(config.domain_id), "--partition", config.partition,
                           "--dds-config", loopback_xml, "--rate", "8", "--duration", "11"});
  REQUIRE(monitor.wait_exit(30s) == 0);
  REQUIRE(run.wait_exit(30s) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  const std::size_t ti = log.index("t_s"), alt = log.index("alt_m"),
                    tas = log.index("airspeed_mps");

  std::istringstream lines(monitor.output());
  int matched = 0, moving = 0;
  for (std::string line; std::getline(lines, line);) {
    double t_s = 0, alt_m = 0, tas_mps = 0;
    if (std::sscanf(line.c_str(), "t %lf s alt %lf m TAS %lf m/s", &t_s, &alt_m, &tas_mps) != 3)
      continue;
    CAPTURE(line);
    // The monitor prints t with 2 decimals, altitude and airspeed with 1: the log row of
    // that time agrees within half a unit of the last printed digit.
    const auto row = std::find_if(log.rows.begin(), log.rows.end(),
                                  [&](const auto& r) { return std::abs(r[ti] - t_s) <= 0.00501; });
    REQUIRE(row != log.rows.end());
    CHECK(std::abs((*row)[alt] - alt_m) <= 0.05 + 1e-9);
    CHECK(std::abs((*row)[tas] - tas_mps) <= 0.05 + 1e-9);
    ++matched;
    if (tas_mps > 1.0) ++moving;
  }
  CHECK(matched >= 20);
  CHECK(moving >= 5);  // lines from the ground roll, where each frame's airspeed differs
  const auto s = summary(dir);
  CHECK(s["dds"]["samples_written"].get<long>() ==
        3 * static_cast<long>(log.rows.size()) + s["dds"]["status_written"].get<long>());
  CHECK(s["dds"]["write_errors"] == 0);
  // SimStatus: at least every 0.25 s of simulation to the frame (1/40 s), and not much
  // more often: once more for each change (engaged, parking ...).
  const double simulated_s = s["simulated_s"].get<double>();
  CHECK(s["dds"]["status_written"].get<double>() >= simulated_s / (0.25 + 1.0 / 40.0));
  CHECK(s["dds"]["status_written"].get<double>() <= 4.0 * simulated_s + 10.0);
}

TEST_CASE(
    "a ControlInput peer flies the run, is held when killed, and then the motion washes out") {
  const dds::DdsConfig config = t::loopback_test_config("run-control");
  const auto dir = out_dir("dds-control");
  t::ChildProcess run(
      run_command(config, free_cruise(dir).string(), dir, {"--duration", "14"}, false));
  // Full right roll stick, from a cockpit that then dies without a word.
  t::ChildProcess peer(t::peer_command(config, {"--topics", "control", "--roll-stick", "1",
                                                "--rate-hz", "50", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  std::this_thread::sleep_for(5s);
  peer.signal(SIGKILL);
  REQUIRE(run.wait_exit(40s) == 0);
  const CsvTable log = read_csv(dir / "log.csv");

  // The cockpit drove: full right stick is aileron -1 (DESIGN.md signs) and the aircraft
  // rolls right, which the trimmed cruise alone never does (its test: wings level).
  const auto driven = times_where(log, "input_source", [](double v) { return v == 2.0; });
  REQUIRE(driven.size() > 40);
  CHECK(at(log, "aileron", driven.front()) == -1.0);
  const auto roll = window(log, "roll_deg", driven.front(), driven.front() + 2.0);
  CHECK(*std::max_element(roll.begin(), roll.end()) > 20.0);

  // Killed: held (aileron stays -1), and 2 s later (--input-timeout's default) washed out.
  const auto held = times_where(log, "input_health", [](double v) { return v == holding; });
  const auto gone = times_where(log, "input_health", [](double v) { return v == lost; });
  REQUIRE_FALSE(held.empty());
  REQUIRE_FALSE(gone.empty());
  for (double a : window(log, "aileron", held.front(), log.rows.back()[log.index("t_s")]))
    CHECK(a == -1.0);
  CHECK(gone.front() - held.front() == doctest::Approx(2.0).epsilon(0.02));
  CHECK(at(log, "motion_state", gone.front() + 0.1) == washing_out);
  // The wash-out takes 2 s (apps/motion_supervisor.hpp); then the platform rests at neutral
  // until the end of the run parks it.
  const auto washed = times_where(log, "motion_state", [](double v) { return v == washing_out; });
  REQUIRE(washed.back() > gone.front() + 2.5);
  check_neutral(log, gone.front() + 2.1, washed.back());

  // The status line (stdout, not a terminal: one line each 0.25 s) shows both states.
  CHECK(run.output().find("INPUT HOLD: DDS ControlInput") != std::string::npos);
  CHECK(run.output().find("INPUT LOST: DDS ControlInput") != std::string::npos);
  const auto s = summary(dir);
  CHECK(s["inputs"]["lost"] == 1);
  CHECK(s["inputs"]["dds_control"]["accepted"].get<long>() > 40);
  CHECK(s["inputs"]["dds_control"]["rejected"] == 0);
  CHECK(s["parked"] == true);
}

TEST_CASE("ControlInput.pause freezes the aircraft and holds the platform until it is cleared") {
  const dds::DdsConfig config = t::loopback_test_config("run-pause");
  const auto dir = out_dir("dds-pause");
  t::ChildProcess peer(
      t::peer_command(config, {"--topics", "control", "--roll-stick", "0", "--pause-from-s", "5",
                               "--pause-until-s", "8", "--rate-hz", "50", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  t::ChildProcess run(run_command(config, free_cruise(dir).string(), dir, {"--duration", "10"}));
  REQUIRE(run.wait_exit(40s) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  // The first block of paused rows (the end of the run pauses again to park).
  const std::size_t ti = log.index("t_s"), pi = log.index("paused");
  double from = -1.0, until = -1.0;
  for (const auto& r : log.rows) {
    if (r[pi] == 1.0 && from < 0.0) from = r[ti];
    if (r[pi] == 0.0 && from >= 0.0) break;
    if (r[pi] == 1.0) until = r[ti];
  }
  REQUIRE(from > 0.0);
  // The peer paused for 3 s of its clock (from 5 to 8 s); the run's simulated time is
  // that wall time less any frames skipped on a loaded host, give or take two frames of
  // sampling.
  CHECK(until - from <= 3.0 + 0.05);
  CHECK(until - from >= 2.0);
  // Frozen: every aircraft and washout value stays exactly as it was when the pause came;
  // the platform, braked to rest over the supervisor's 0.5 s (apps/motion_supervisor.hpp)
  // if it moved, stays where that brought it.
  for (const char* c : {"alt_m", "lat_deg", "airspeed_mps", "roll_deg", "wo_tilt_pitch_deg"}) {
    CAPTURE(c);
    const auto v = window(log, c, from, until);
    CHECK(*std::max_element(v.begin(), v.end()) == *std::min_element(v.begin(), v.end()));
  }
  for (const char* c : {"plat_x_m", "plat_pitch_deg"}) {
    CAPTURE(c);
    const auto v = window(log, c, from + 0.5 + 0.025, until);
    REQUIRE(v.size() > 40);
    CHECK(*std::max_element(v.begin(), v.end()) == *std::min_element(v.begin(), v.end()));
  }
  // Resumed: the aircraft flies on (its position moves again).
  CHECK(at(log, "lat_deg", until + 0.5) != at(log, "lat_deg", until));
  CHECK(at(log, "paused", until + 0.5) == 0.0);
}

TEST_CASE("--source dds-motion: a surge specific force gives the washout's surge onset cue") {
  const dds::DdsConfig config = t::loopback_test_config("run-motion");
  const auto dir = out_dir("dds-motion");
  t::ChildProcess run(
      run_command(config, "cruise.yaml", dir, {"--source", "dds-motion", "--duration", "13"}));
  t::ChildProcess monitor({t::build_path("apps/aeroworks"), "monitor", "--domain",
                           std::to_string(config.domain_id), "--partition", config.partition,
                           "--dds-config", loopback_xml, "--rate", "4", "--duration", "8"});
  std::this_thread::sleep_for(4s);  // engaged (3 s) and resting at neutral
  t::ChildProcess peer(t::peer_command(
      config, {"--topics", "motion", "--surge-mps2", "2", "--rate-hz", "50", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  std::this_thread::sleep_for(4s);
  peer.signal(SIGKILL);
  REQUIRE(run.wait_exit(40s) == 0);
  REQUIRE(monitor.wait_exit(30s) == 0);
  const CsvTable log = read_csv(dir / "log.csv");

  // The built-in aircraft is not flown: the run publishes no AircraftState, so a display
  // sees the platform and no aircraft (not one standing still at the scenario's start).
  std::istringstream lines(monitor.output());
  int platform_lines = 0, aircraft_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find(" | pose ") != std::string::npos) ++platform_lines;
    if (line.rfind("t ", 0) == 0) ++aircraft_lines;
  }
  CHECK(platform_lines >= 10);
  CHECK(aircraft_lines == 0);
  const auto s = summary(dir);
  CHECK(s["dds"]["samples_written"].get<long>() ==
        2 * static_cast<long>(log.rows.size()) + s["dds"]["status_written"].get<long>());

  const auto on = times_where(log, "fx_head_mps2", [](double v) { return v == 2.0; });
  REQUIRE(on.size() > 40);
  const double t_on = on.front();
  CHECK(max_abs(window(log, "plat_x_m", t_on - 1.0, t_on - 0.05)) < 1e-4);  // at rest before
  // The classical washout's translational channel: the surge, scaled by 0.3 and limited to
  // 0.35 m/s^2 (data/washout/classical.yaml), passes its high-pass at the onset nearly
  // whole, and the platform moves forward; the sustained part becomes a nose-up tilt.
  const auto hp = window(log, "wo_hp_fx_mps2", t_on, t_on + 1.0);
  CHECK(*std::max_element(hp.begin(), hp.end()) > 0.25);
  CHECK(*std::max_element(hp.begin(), hp.end()) <= 0.35 + 1e-9);
  const auto x = window(log, "plat_x_m", t_on, t_on + 2.0);
  CHECK(*std::max_element(x.begin(), x.end()) > 0.002);
  const auto tilt = window(log, "wo_tilt_pitch_deg", t_on + 1.5, t_on + 3.0);
  CHECK(*std::min_element(tilt.begin(), tilt.end()) > 1.0);

  // The outside simulator killed: its cue is held, then the platform returns to neutral.
  const auto gone = times_where(log, "input_health", [](double v) { return v == lost; });
  REQUIRE_FALSE(gone.empty());
  const auto washed = times_where(log, "motion_state", [](double v) { return v == washing_out; });
  REQUIRE(washed.back() > gone.front() + 2.5);
  check_neutral(log, gone.front() + 2.1, washed.back());
  CHECK(summary(dir)["inputs"]["dds_motion"]["accepted"].get<long>() > 40);
  // The outside simulator's first sample, when it took the platform over, is an event as
  // every change of source is: said once, at about when the cue came on.
  int taken_over = 0;
  const auto events = summary(dir)["inputs"]["events"];
  for (const auto& e : events) {
    if (e["event"] != "motion from the DDS MotionInput: it drives") continue;
    ++taken_over;
    CHECK(std::abs(e["t_s"].get<double>() - t_on) < 0.1);
  }
  CHECK(taken_over == 1);
}

TEST_CASE("out-of-range ControlInput samples are rejected, counted and never fly the aircraft") {
  const dds::DdsConfig config = t::loopback_test_config("run-bad");
  const auto dir = out_dir("dds-bad");
  t::ChildProcess peer(t::peer_command(
      config, {"--topics", "control", "--bad", "stick", "--rate-hz", "50", "--duration-s", "0"}));
  REQUIRE(peer.wait_for_line("ready", 5s));
  t::ChildProcess run(run_command(config, "cruise.yaml", dir, {"--duration", "3"}));
  REQUIRE(run.wait_exit(30s) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  CHECK(times_where(log, "input_source", [](double v) { return v != 0.0; }).empty());
  const auto s = summary(dir);
  CHECK(s["inputs"]["dds_control"]["accepted"] == 0);
  CHECK(s["inputs"]["dds_control"]["rejected"].get<long>() > 20);
  CHECK(s["inputs"]["dds_control"]["rejected_by_fault"]["out of range"] ==
        s["inputs"]["dds_control"]["rejected"]);
}

TEST_CASE("a flood of malformed samples is counted, and neither floods stderr nor stops the run") {
  // A cockpit flying the run, and a second writer sending 2000 samples a second that no
  // reader can deserialize. Cyclone DDS says so once per sample; the run shows the first
  // few of those messages, counts the rest, and keeps flying on the good samples.
  const dds::DdsConfig config = t::loopback_test_config("run-malformed");
  const auto dir = out_dir("dds-malformed");
  t::ChildProcess good(t::peer_command(config, {"--topics", "control", "--roll-stick", "0",
                                                "--rate-hz", "50", "--duration-s", "0"}));
  t::ChildProcess bad(t::peer_command(config, {"--topics", "control", "--bad", "malformed",
                                               "--rate-hz", "2000", "--duration-s", "0"}));
  REQUIRE(good.wait_for_line("ready", 5s));
  REQUIRE(bad.wait_for_line("ready", 5s));
  std::string shell = "exec";
  for (const std::string& a : run_command(config, "cruise.yaml", dir, {"--duration", "4"}))
    shell += " '" + a + "'";
  const auto err = dir / "stderr.txt";
  shell += " 2>'" + err.string() + "'";
  t::ChildProcess run({"/bin/sh", "-c", shell});
  REQUIRE(run.wait_exit(40s) == 0);
  std::ifstream in(err);
  int cyclone_lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("cyclonedds: ", 0) == 0) ++cyclone_lines;
  }
  CHECK(cyclone_lines > 0);
  CHECK(cyclone_lines <= 10);
  const auto s = summary(dir);
  CHECK(s["dds"]["malformed_samples"].get<long>() > 1000);
  CHECK(s["dds"]["cyclone_messages"].get<long>() >= s["dds"]["malformed_samples"].get<long>());
  CHECK(s["dds"]["first_malformed"].get<std::string>().find("AeroWorks_ControlInput") !=
        std::string::npos);
  REQUIRE_FALSE(s["dds"]["events"].empty());
  CHECK(s["dds"]["events"].back()["event"].get<std::string>().find("could not be deserialized") !=
        std::string::npos);
  // The good writer flew the whole run: never lost, most of its samples taken.
  CHECK(s["inputs"]["lost"] == 0);
  CHECK(s["inputs"]["dds_control"]["accepted"].get<long>() > 100);
}
