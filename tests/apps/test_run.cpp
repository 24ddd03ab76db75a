// aeroworks run end to end: the real executable on the shipped scenarios, asserted on the
// log it writes (thesis 8.7), on a pseudo-terminal standing in for the Maestro, and under
// SIGTERM.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/csv_log.hpp"
#include "apps/scenario.hpp"
#include "apps/simulator.hpp"
#include "common/units.hpp"
#include "tests/apps/run_log_support.hpp"
#include "tests/comms/maestro_decoder.hpp"
#include "tests/comms/pty_peer.hpp"

using aw::apps::CsvTable;
using aw::apps::read_csv;
using namespace aw::apps::testing;

namespace {

const std::filesystem::path source = AW_SOURCE_DIR;

// `aeroworks run` of a scenario as a child process; in_child runs between fork and exec
// (to redirect its output or set its limits).
pid_t spawn_run(const std::filesystem::path& scenario, const std::filesystem::path& dir,
                std::vector<std::string> extra, const std::function<void()>& in_child = {}) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (in_child) in_child();
    std::vector<std::string> args = {AW_AEROWORKS, "run", scenario.string(), "--out", dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(AW_AEROWORKS, argv.data());
    _exit(127);
  }
  return pid;
}

// The cruise scenario in real time, quietly.
pid_t spawn_cruise(const std::filesystem::path& dir, std::vector<std::string> extra) {
  extra.emplace_back("--quiet");
  return spawn_run(source / "data/scenarios/cruise.yaml", dir, extra);
}

int exit_status(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE_MESSAGE(WIFEXITED(status), "ended by signal ", WTERMSIG(status));
  return WEXITSTATUS(status);
}

// Whether the file appears within two minutes (looked for every 5 ms).
bool appears(const std::filesystem::path& file) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(file) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::filesystem::exists(file);
}

// The signal that ended the child, 0 if it exited.
int ending_signal(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

// The far end of a pseudo-terminal, standing in for a Maestro: what the run writes to it.
// Given error bits, it answers every Get Errors (0xA1, never a data byte) with them; given
// a deaf time, it reads nothing for that long, as a Maestro whose USB link stalls; given a
// trickle, it reads at most that many bytes every 50 ms, as one that drains too slowly.
class PtyPeer {
 public:
  explicit PtyPeer(std::uint16_t error_bits = 0,
                   std::chrono::milliseconds deaf = std::chrono::milliseconds(0),
                   std::size_t trickle = 0) {
    REQUIRE(openpty(&master_, &slave_, name_, nullptr, nullptr) == 0);
    // The slave stays open in this process too, so the device exists until the run opens it.
    reader_ = std::thread([this, error_bits, deaf, trickle] {
      std::this_thread::sleep_for(deaf);
      std::uint8_t buf[4096];
      while (!done_) {
        if (trickle > 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        pollfd p{master_, POLLIN, 0};
        if (poll(&p, 1, 50) > 0 && (p.revents & POLLIN)) {
          const ssize_t n =
              read(master_, buf, trickle > 0 ? std::min(trickle, sizeof buf) : sizeof buf);
          if (n > 0) bytes_.insert(bytes_.end(), buf, buf + n);
          for (ssize_t k = 0; error_bits != 0 && k < n; ++k) {
            const std::uint8_t reply[2] = {static_cast<std::uint8_t>(error_bits & 0xFF),
                                           static_cast<std::uint8_t>(error_bits >> 8)};
            if (buf[k] != 0xA1) continue;
            const ssize_t written = write(master_, reply, 2);  // a lost reply: a test fails
            (void)written;
          }
        }
      }
    });
  }
  ~PtyPeer() { stop(); }
  PtyPeer(const PtyPeer&) = delete;
  PtyPeer& operator=(const PtyPeer&) = delete;
  std::string device() const { return name_; }
  // Everything the run wrote, once the last of it has had time to arrive.
  const std::vector<std::uint8_t>& stop() {
    if (reader_.joinable()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      done_ = true;
      reader_.join();
      // What is still in the buffer (a trickle leaves most of it) is the run's too: read
      // whole, so that no frame is cut where the reader stopped.
      std::uint8_t buf[4096];
      for (pollfd p{master_, POLLIN, 0}; poll(&p, 1, 0) > 0 && (p.revents & POLLIN);) {
        const ssize_t n = read(master_, buf, sizeof buf);
        if (n <= 0) break;
        bytes_.insert(bytes_.end(), buf, buf + n);
      }
      close(slave_);
      close(master_);
    }
    return bytes_;
  }

 private:
  int master_ = -1, slave_ = -1;
  char name_[256] = {};
  std::atomic<bool> done_{false};
  std::vector<std::uint8_t> bytes_;
  std::thread reader_;
};

int run_aeroworks(const std::string& args) {
  const std::string cmd = std::string("\"") + AW_AEROWORKS + "\" run " + args + " --quiet";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST_CASE("take-off: a surge spike at brake release, a nose-up tilt while accelerating, no limit") {
  const auto dir = out_dir("takeoff");
  REQUIRE(run_aeroworks((source / "data/scenarios/takeoff.yaml").string() + " --fast --out " +
                        dir.string()) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  // Brakes come off at 5 s: the high-passed surge acceleration spikes forward and the
  // platform moves forward, more than anything seen while the brakes held.
  const double before = max_of(window(log, "plat_x_m", 3.0, 5.0));
  const auto held = window(log, "wo_hp_fx_mps2", 3.0, 5.0);
  const double spike = max_of(window(log, "wo_hp_fx_mps2", 5.0, 6.5));
  CHECK(spike > 0.1);
  CHECK(spike > 5.0 * std::max(max_of(held), -min_of(held)));
  CHECK(max_of(window(log, "plat_x_m", 5.0, 8.0)) > before + 0.005);
  // The sustained acceleration of the ground roll becomes a positive pitch tilt.
  CHECK(min_of(window(log, "wo_tilt_pitch_deg", 10.0, 30.0)) > 2.0);
  CHECK(min_of(window(log, "fx_head_mps2", 10.0, 30.0)) > 0.5);
  // The platform leaves its park, runs, and is parked again at the end.
  CHECK(max_of(window(log, "out_of_range", 0.0, 1e9)) == 0.0);
  const auto s = summary(dir);
  CHECK(s["parked"] == true);
  CHECK(s["frames_limited"]["pose"] == 0);
  // The SportStar's method is 'auto': BDF on the runway, Adams once the climb is clear of
  // the gear's band, and no switch back.
  CHECK(s["integrator"]["method_switches"] == 1);
  // Rotation and lift-off at the SportStar's speeds: it rotates at 45-50 KIAS (23.1-25.7
  // m/s) and lifts off at 50-60 KIAS, far below the 50 m/s of a wing that is never rotated.
  const std::size_t t = log.index("t_s"), v = log.index("airspeed_mps");
  const std::size_t pitch = log.index("pitch_deg"), h = log.index("h_agl_m");
  const double h_ground = window(log, "h_agl_m", 4.0, 5.0).back();
  const auto first = [&](auto&& condition) {
    return *std::find_if(log.rows.begin(), log.rows.end(), condition);
  };
  const auto rotation = first([&](const auto& r) { return r[t] > 10.0 && r[pitch] > 1.0; });
  const auto lift_off = first([&](const auto& r) { return r[h] > h_ground + 0.3; });
  CHECK(rotation[v] > 23.1);
  CHECK(rotation[v] < 25.7);
  CHECK(lift_off[v] > 25.7);
  CHECK(lift_off[v] < 30.9);
  // A steady climb-out: climbing all the time, nose up, wings level, above the stall.
  const double t_climb = lift_off[t] + 2.0;
  CHECK(max_of(window(log, "vd_mps", t_climb, 45.0)) < -1.0);
  CHECK(min_of(window(log, "pitch_deg", t_climb, 45.0)) > 5.0);
  CHECK(max_of(window(log, "pitch_deg", t_climb, 45.0)) < 20.0);
  CHECK(max_of(window(log, "roll_deg", t_climb, 45.0)) < 5.0);
  CHECK(min_of(window(log, "roll_deg", t_climb, 45.0)) > -5.0);
  CHECK(min_of(window(log, "airspeed_mps", t_climb, 45.0)) > 23.6);  // flaps-15 stall
  CHECK(max_of(window(log, "h_agl_m", 40.0, 45.0)) > 20.0);          // it flew
  CHECK(std::filesystem::file_size(dir / "motion.png") > 10000);
  CHECK(std::filesystem::exists(dir / "motion.svg"));
}

TEST_CASE("roll: the platform rolls with each onset, returns, and tilts back when the roll stops") {
  const auto dir = out_dir("roll");
  REQUIRE(run_aeroworks((source / "data/scenarios/roll.yaml").string() + " --fast --out " +
                        dir.string()) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  // Left roll from 5 to 7 s (p < 0): the platform rolls left at the onset ...
  CHECK(min_of(window(log, "p_dps", 5.2, 7.0)) < -10.0);
  CHECK(min_of(window(log, "plat_roll_deg", 5.0, 7.0)) < -1.0);
  // ... tilts the other way when the roll stops, and comes back to neutral.
  CHECK(max_of(window(log, "plat_roll_deg", 7.2, 10.0)) > 0.3);
  CHECK(std::abs(window(log, "plat_roll_deg", 12.4, 12.5).back()) < 0.3);
  // Right roll from 13 to 15 s: the mirror image.
  CHECK(max_of(window(log, "plat_roll_deg", 13.0, 15.0)) > 1.0);
  CHECK(min_of(window(log, "plat_roll_deg", 15.2, 18.0)) < -0.3);
}

TEST_CASE("cruise: a trimmed aircraft with no input holds its altitude and the platform rests") {
  const auto dir = out_dir("cruise");
  REQUIRE(run_aeroworks((source / "data/scenarios/cruise.yaml").string() + " --fast --out " +
                        dir.string()) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  const auto alt = window(log, "alt_m", 0.0, 60.0);
  CHECK(max_of(alt) - min_of(alt) < 1.0);
  // The steady cue of level flight is a steady nose-up tilt (f_x = g sin theta): once
  // engaged the platform holds still. Adams' error control at the SportStar's rtol of 1e-5
  // leaves a ripple of about 0.01 m/s^2 in the specific force (the otolith threshold is
  // about 0.17 m/s^2), which moves the pose by thousandths of a degree: no servo target
  // may change by more than one Maestro count (a quarter microsecond, 0.025 deg here).
  const auto spread = [&](const char* c) {
    const auto v = window(log, c, 20.0, 60.0);
    return max_of(v) - min_of(v);
  };
  for (const char* c : {"plat_x_m", "plat_y_m", "plat_z_m"}) {
    CAPTURE(c);
    CHECK(spread(c) < 1e-3);
  }
  for (const char* c : {"plat_pitch_deg", "plat_roll_deg"}) {
    CAPTURE(c);
    CHECK(spread(c) < 1e-2);
  }
  for (const char* c :
       {"target1_qus", "target2_qus", "target3_qus", "target4_qus", "target5_qus", "target6_qus"}) {
    CAPTURE(c);
    CHECK(spread(c) <= 1.0);
  }
}

TEST_CASE("flap settings beyond the aircraft's travel fail the run's set-up at their line") {
  const auto dir = out_dir("flaps");
  const auto error_of = [&](const std::string& name,
                            const std::function<void(std::string&)>& edit) {
    const auto file = scenario_copy("takeoff.yaml", dir / name, edit);
    try {
      (void)aw::apps::load_run_setup(aw::apps::load_scenario(file));
    } catch (const aw::YamlError& e) {
      return std::string(e.what()).substr(file.string().size());
    }
    return std::string("no error");
  };
  // The SportStar's split flaps travel 0 to 30 deg (data/aircraft/sportstar.yaml).
  CHECK(error_of("initial.yaml",
                 [](std::string& t) { replace_once(t, "flaps_deg: 15}", "flaps_deg: 40}"); }) ==
        ":18: initial.controls.flaps_deg: 40 deg is outside the flap range of Evektor "
        "SportStar (estimated), [0, 30] deg");
  CHECK(error_of("ramp.yaml", [](std::string& t) {
          replace_once(t, "inputs:\n",
                       "inputs:\n  - {t_s: 1, control: flaps_deg, ramp: -5, duration_s: 1}\n");
        }).find(": inputs[0].ramp: -5 deg is outside the flap range") != std::string::npos);
  CHECK(error_of("full.yaml", [](std::string& t) {
          replace_once(t, "inputs:\n", "inputs:\n  - {t_s: 1, control: flaps_deg, set: 30}\n");
        }) == "no error");
  // Steps, sines and doublets add to the flaps' 15 deg: followed frame by frame, the first
  // frame beyond the travel is said at the input's line.
  CHECK(error_of("step.yaml",
                 [](std::string& t) {
                   replace_once(
                       t, "inputs:\n",
                       "inputs:\n  - {t_s: 1, control: flaps_deg, step: 30, duration_s: 2}\n");
                 })
            .find(": inputs[0].step: at 1 s it takes the flaps to 45 deg: 45 deg is outside") !=
        std::string::npos);
  CHECK(error_of("sine.yaml", [](std::string& t) {
          replace_once(t, "inputs:\n",
                       "inputs:\n  - {t_s: 1, control: flaps_deg, sine: 20, frequency_hz: 1, "
                       "duration_s: 2}\n");
        }).find(": inputs[0].sine: at 1.") != std::string::npos);
  CHECK(error_of("small-doublet.yaml", [](std::string& t) {
          replace_once(t, "inputs:\n",
                       "inputs:\n  - {t_s: 1, control: flaps_deg, doublet: 10, duration_s: 2}\n");
        }) == "no error");
}

TEST_CASE("a fault ends the run with status 1, parked, and says when and why") {
  // The cruise 20 m above the runway, pushed 30 deg nose down, with no expect limits.
  const auto dir = out_dir("fault");
  const auto file = scenario_copy("cruise.yaml", dir / "dive.yaml", [](std::string& text) {
    replace_once(text, "  alt_m: 1000\n", "  alt_m: 20\n");
    replace_once(text, "  euler_deg: [0, 0, 90]\n", "  euler_deg: [0, -30, 90]\n");
    replace_once(text, "  trim: level\n", "");
    text = text.substr(0, text.find("expect:"));
  });
  const auto err = dir / "err.txt";
  CHECK(run_aeroworks(file.string() + " --fast --out " + dir.string() + " 2>" + err.string()) == 1);
  const auto s = summary(dir);
  CHECK(s["stop_reason"] == "ground impact");
  CHECK(s["parked"] == true);
  // 20 m at 50 m/s down a 30 deg path: the ground in about 0.8 s.
  const CsvTable log = read_csv(dir / "log.csv");
  const std::size_t frozen = log.index("frozen");
  std::size_t first = 0;
  while (first < log.rows.size() && log.rows[first][frozen] == 0.0) ++first;
  REQUIRE(first < log.rows.size());
  const double t_fault = log.rows[first][log.index("t_s")];
  CAPTURE(t_fault);
  // 20 m at a 25 m/s sink with g: 0.70 s; the wing's lift, slowing the sink as the nose
  // comes up, makes it about 0.8 s.
  CHECK(t_fault > 0.6);
  CHECK(t_fault < 1.0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::ostringstream said;
  said << "stopped by a fault at " << std::fixed << std::setprecision(3) << t_fault
       << " s: ground impact";
  CHECK_MESSAGE(text.find(said.str()) != std::string::npos, text);
}

TEST_CASE("an input and an event on the last frame take effect there") {
  // 2 s at 40 Hz: the last frame starts at 1.975 s, where a sum of 79 steps of 0.025 s
  // falls short of the time the scenario gives.
  const auto dir = out_dir("last-frame");
  const auto file = scenario_copy("cruise.yaml", dir / "last.yaml", [](std::string& text) {
    replace_once(text, "duration_s: 60\n", "duration_s: 2\n");
    text = text.substr(0, text.find("expect:"));
    text += "inputs:\n  - {t_s: 1.975, control: elevator, set: 0.05}\n";
    text += "events:\n  - {t_s: 1.975, event: pause}\n";
  });
  REQUIRE(run_aeroworks(file.string() + " --fast --out " + dir.string()) == 0);
  const CsvTable log = read_csv(dir / "log.csv");
  const std::size_t t = log.index("t_s"), elevator = log.index("elevator"),
                    paused = log.index("paused");
  // The row of the frame from 1.975 to 2.0 s, the last before the park.
  std::size_t last = 0;
  while (last < log.rows.size() && log.rows[last][t] < 2.0 - 1e-9) ++last;
  REQUIRE(last < log.rows.size());
  CHECK(log.rows[last][t] == doctest::Approx(2.0));
  CHECK(log.rows[last][elevator] == 0.05);
  CHECK(log.rows[last][paused] == 1.0);
  CHECK(log.rows[last - 1][elevator] != 0.05);
  CHECK(log.rows[last - 1][paused] == 0.0);
}

TEST_CASE("a crossed expect limit fails the run and names the scenario line") {
  const auto dir = out_dir("expect");
  const auto file = scenario_copy("cruise.yaml", dir / "expect.yaml", [](std::string& text) {
    replace_once(text, "{column: alt_m, min: 995, max: 1005}",
                 "{column: alt_m, min: 995, max: 999}");
  });
  const int rc =
      run_aeroworks(file.string() + " --fast --duration 5 --out " + dir.string() + " 2>/dev/null");
  CHECK(rc == 1);
  const auto s = summary(dir);
  REQUIRE(s["expect_failures"].size() == 1);
  CHECK(s["expect_failures"][0].get<std::string>().find("alt_m") != std::string::npos);
  // The input columns are log columns too: a scripted run's controls are the script's (0)
  // and live (0) throughout.
  const auto inputs = scenario_copy("cruise.yaml", dir / "inputs.yaml", [](std::string& text) {
    replace_once(text, "{column: alt_m, min: 995, max: 1005}",
                 "{column: input_source, max: 0}\n  - {column: input_health, max: 0}");
  });
  CHECK(run_aeroworks(inputs.string() + " --fast --duration 2 --out " +
                      (dir / "inputs").string()) == 0);
  // A check from 25 s on in a run cut to 2 s applies to no row: said, not passed quietly.
  const auto late = scenario_copy("cruise.yaml", dir / "late.yaml", [](std::string& text) {
    replace_once(text, "{column: alt_m, min: 995, max: 1005}",
                 "{column: alt_m, max: 0, after_s: 25}");
  });
  CHECK(run_aeroworks(late.string() + " --fast --duration 2 --out " + (dir / "late").string() +
                      " 2>/dev/null") == 0);
  const auto unchecked = summary(dir / "late")["expect_unchecked"];
  REQUIRE(unchecked.size() == 1);
  CHECK(unchecked[0].get<std::string>().find("no row was checked, after_s 25 s") !=
        std::string::npos);
}

// A --fast run of the scenario into `out`: its exit status and what it wrote on stderr.
struct Ran {
  int rc;
  std::string err;
};
Ran run_fast(const std::filesystem::path& scenario, const std::filesystem::path& out) {
  const std::filesystem::path err = out.string() + ".err";
  const int rc =
      run_aeroworks(scenario.string() + " --fast --out " + out.string() + " 2>" + err.string());
  std::ifstream in(err);
  return {rc, std::string((std::istreambuf_iterator<char>(in)), {})};
}

TEST_CASE("an initial trim the aircraft cannot fly fails before the first frame at its key") {
  // A 30 deg climb at 50 m/s asks the 600 kg SportStar for 147 kW to climb alone (its
  // weight times the 25 m/s it rises), twice its engine's 73.5 kW before any drag.
  const auto dir = out_dir("trim-start");
  const auto steep = scenario_copy("cruise.yaml", dir / "steep.yaml", [](std::string& text) {
    replace_once(text, "  trim: level\n", "  trim: level\n  flight_path_deg: 30\n");
  });
  const auto [rc, text] = run_fast(steep, dir / "out");
  CHECK(rc == 1);
  CHECK_MESSAGE(
      text.find(steep.string() + ":15: initial.trim: the aircraft cannot be trimmed so: ") !=
          std::string::npos,
      text);
  CHECK_FALSE(std::filesystem::exists(dir / "out" / "log.csv"));
}

TEST_CASE("a start with the gear pressed deep into the runway fails before the first frame") {
  // The take-off without its ground trim, from a given CG height over the runway at 237 m:
  // the SportStar's nose and main wheels are 1.05 m below its CG at zero pitch.
  const auto dir = out_dir("gear-start");
  const auto start_at = [&](const std::string& alt) {
    return scenario_copy("takeoff.yaml", dir / ("start-" + alt + ".yaml"), [&](std::string& text) {
      replace_once(text, "  alt_m: 237\n", "  alt_m: " + alt + "\n");
      replace_once(text, "  trim: ground\n", "  ground_elevation_m: 237\n");
    });
  };
  // 0.5 m up: the wheels 0.55 m into the runway, eleven times the 0.05 m the springs give
  // under the weight they share.
  const auto deep = start_at("237.5");
  const auto [rc, text] = run_fast(deep, dir / "deep");
  CHECK(rc == 1);
  CHECK_MESSAGE(text.find(deep.string() + ":14: initial.alt_m: the gear is pressed up to 0.55 m") !=
                    std::string::npos,
                text);
  CHECK(text.find("Raise alt_m by 0.55 m") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "deep" / "log.csv"));
  // 1.0 m up: the wheels 0.05 m in, about where the weight puts them: a start like any.
  CHECK(run_aeroworks(start_at("238.0").string() + " --fast --duration 2 --out " +
                      (dir / "static").string()) == 0);
}

TEST_CASE(
    "--serial: one Set Multiple Targets frame per frame, every target inside the servo range") {
  PtyPeer peer;
  const auto dir = out_dir("serial");
  // In real time, as a real Maestro takes frames: 1 s of the scenario, then the park.
  const int rc =
      run_aeroworks((source / "data/scenarios/roll.yaml").string() + " --duration 1 --serial " +
                    peer.device() + " --out " + dir.string());
  const std::vector<std::uint8_t>& bytes = peer.stop();
  REQUIRE(rc == 0);
  const CsvTable log = read_csv(dir / "log.csv");

  // Decode the byte stream as the Maestro would (user's guide, compact protocol).
  // The servos' travel in the platform file: +/-60 deg at 10 us/deg about 1500 us.
  const int lowest = 4 * 900, highest = 4 * 2100;
  std::size_t frames = 0, i = 0;
  bool in_range = true;
  while (i < bytes.size()) {
    const std::uint8_t cmd = bytes[i];
    if (cmd == 0x9F) {
      REQUIRE(i + 3 <= bytes.size());
      const std::size_t n = bytes[i + 1];
      REQUIRE(n == 6);
      REQUIRE(i + 3 + 2 * n <= bytes.size());
      for (std::size_t k = 0; k < n; ++k) {
        const int target = bytes[i + 3 + 2 * k] | (bytes[i + 4 + 2 * k] << 7);
        in_range = in_range && target >= lowest && target <= highest;  // never 0
      }
      ++frames;
      i += 3 + 2 * n;
    } else if (cmd == 0x87 || cmd == 0x89 || cmd == 0x84) {
      i += 4;  // Set Speed / Set Acceleration at start-up
    } else if (cmd == 0xA1) {
      i += 1;  // Get Errors poll
    } else if (cmd == 0x90) {
      i += 2;
    } else {
      FAIL("unexpected byte 0x" << std::hex << int(cmd) << " at " << std::dec << i);
    }
  }
  CHECK(in_range);
  CHECK(frames == log.rows.size());
  CHECK(summary(dir)["serial"]["frames_dropped"] == 0);
}

TEST_CASE(
    "SIGTERM or SIGHUP or SIGINT mid-run parks the platform and leaves a complete log, then the "
    "process ends by that signal") {
  // SIGHUP: the terminal or SSH session closed; SIGINT: Ctrl-C. The run ends by the signal
  // once its outputs are written, so a shell's loop of runs stops at Ctrl-C.
  for (const int signal : {SIGTERM, SIGHUP, SIGINT}) {
    CAPTURE(signal);
    const auto dir = out_dir("sigterm");
    const pid_t pid = spawn_cruise(dir, {});
    std::this_thread::sleep_for(std::chrono::milliseconds(5000));  // engaged and running
    REQUIRE(kill(pid, signal) == 0);
    CHECK(ending_signal(pid) == signal);
    const auto s = summary(dir);
    CHECK(s["stop_reason"] == "stopped by signal");
    CHECK(s["parked"] == true);
    CHECK(s["simulated_s"].get<double>() < 30.0);
    const CsvTable log = read_csv(dir / "log.csv");  // throws on a torn row
    REQUIRE(log.rows.size() > 40);
    CHECK(log.rows.back()[log.index("motion_state")] == 0.0);  // parked
    CHECK(s["timing"]["overruns"].get<int>() >= 0);
  }
}

TEST_CASE("a stop signal while gnuplot draws a long log ends the drawing, not the outputs") {
  // 30 s at 1000 Hz: a 30 MB log whose plots take gnuplot seconds. gnuplot's log file is
  // made as it starts; a SIGINT then is one after the run and its park.
  const auto dir = out_dir("signal-during-plots");
  const pid_t pid = spawn_run(source / "data/scenarios/cruise.yaml", dir,
                              {"--rate", "1000", "--duration", "30", "--fast", "--quiet"});
  REQUIRE(appears(dir / "motion.gnuplot.log"));
  REQUIRE(kill(pid, SIGINT) == 0);
  CHECK(ending_signal(pid) == SIGINT);
  // gnuplot was ended: no half-written image is left; the script stays to draw them later.
  CHECK_FALSE(std::filesystem::exists(dir / "motion.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "motion.svg"));
  CHECK(std::filesystem::exists(dir / "motion.gp"));
  const auto s = summary(dir);
  CHECK(s["stop_reason"] == "end of scenario");
  CHECK(s["parked"] == true);
  const CsvTable log = read_csv(dir / "log.csv");
  CHECK(log.rows.size() >= 30 * 1000);
}

TEST_CASE("a stop signal ignored when the run starts stays ignored, as nohup asks") {
  const auto dir = out_dir("nohup");
  const pid_t pid = spawn_run(source / "data/scenarios/cruise.yaml", dir,
                              {"--duration", "3", "--quiet"}, [] { signal(SIGHUP, SIG_IGN); });
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  REQUIRE(kill(pid, SIGHUP) == 0);  // the terminal closed
  CHECK(exit_status(pid) == 0);
  CHECK(summary(dir)["stop_reason"] == "end of scenario");
}

TEST_CASE("a stop signal while trim's gnuplot draws a long sweep ends the drawing") {
  // Some 9500 trimmed points: seconds of gnuplot, whose log file is made as it starts.
  const auto dir = out_dir("trim-signal");
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string out = dir.string();
    execl(AW_AEROWORKS, AW_AEROWORKS, "trim", "--aircraft",
          (source / "data/aircraft/f16.yaml").c_str(), "--sweep",
          "airspeed=130ft/s:800ft/s:0.07ft/s", "--format", "csv", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  REQUIRE(appears(dir / "trim_sweep.gnuplot.log"));
  REQUIRE(kill(pid, SIGINT) == 0);
  CHECK(ending_signal(pid) == SIGINT);
  // No gnuplot left drawing behind it either: none of its images comes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  CHECK_FALSE(std::filesystem::exists(dir / "trim_sweep.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "trim_sweep.svg"));
  CHECK(std::filesystem::exists(dir / "trim_sweep.csv"));
}

TEST_CASE("a reader of the status output that goes away does not stop the run or its park") {
  // `aeroworks run ... | head -1`: the pipe's reader is gone before the first status line.
  int ends[2];
  REQUIRE(pipe(ends) == 0);
  const auto dir = out_dir("closed-stdout");
  const pid_t pid =
      spawn_run(source / "data/scenarios/roll.yaml", dir, {"--duration", "3", "--fast"}, [&] {
        dup2(ends[1], STDOUT_FILENO);
        close(ends[0]);
        close(ends[1]);
      });
  close(ends[0]);
  close(ends[1]);
  CHECK(exit_status(pid) == 0);
  const auto s = summary(dir);
  CHECK(s["stop_reason"] == "end of scenario");
  CHECK(s["parked"] == true);
  const CsvTable log = read_csv(dir / "log.csv");
  CHECK(log.rows.back()[log.index("motion_state")] == 0.0);
}

TEST_CASE("a log that cannot be written parks the platform and fails the run naming the file") {
  // A file size limit stands in for a full disk: the log's first write, of the 64 KiB it
  // buffers, fails (EFBIG, where a full disk gives ENOSPC), while summary.json still fits.
  PtyPeer peer;
  const auto dir = out_dir("log-full");
  const pid_t pid = spawn_run(source / "data/scenarios/roll.yaml", dir,
                              {"--duration", "8", "--quiet", "--serial", peer.device()}, [] {
                                const rlimit limit{64 * 1024, 64 * 1024};
                                setrlimit(RLIMIT_FSIZE, &limit);
                              });
  CHECK(exit_status(pid) == 1);
  peer.stop();
  const auto s = summary(dir);
  CHECK(s["stop_reason"] == "log write failed");
  CHECK(s["log_error"].get<std::string>().find("log.csv: write failed") != std::string::npos);
  CHECK(s["parked"] == true);
  CHECK(s["simulated_s"].get<double>() < 8.0);
  // The frames went on to the servos after the log's last row: the park, at 40 Hz for 3 s.
  std::ifstream written(dir / "log.csv");
  const auto rows = static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(written), std::istreambuf_iterator<char>(), '\n'));
  CHECK(s["serial"]["frames_sent"].get<std::size_t>() >= rows + 3 * 40);
  // The file ends on a whole row, not where the refused write stopped: every line has
  // the header's number of cells, and the last ends in a newline.
  std::ifstream again(dir / "log.csv");
  const std::string text((std::istreambuf_iterator<char>(again)), {});
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  std::istringstream lines(text);
  std::string header, line;
  std::getline(lines, header);
  const auto cells = std::count(header.begin(), header.end(), ',');
  bool whole = true;
  while (std::getline(lines, line))
    whole = whole && std::count(line.begin(), line.end(), ',') == cells;
  CHECK(whole);
  CHECK(s["serial"]["frames_dropped"] == 0);
}

TEST_CASE("a summary.json that cannot be written is said before the first frame") {
  const auto dir = out_dir("summary-blocked");
  std::filesystem::create_directories(dir / "summary.json" / "in-the-way");
  const auto err = dir / "err.txt";
  CHECK(run_aeroworks((source / "data/scenarios/cruise.yaml").string() + " --duration 1 --out " +
                      dir.string() + " 2>" + err.string()) == 1);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK_MESSAGE(text.find((dir / "summary.json").string() + ": cannot create: Is a directory") !=
                    std::string::npos,
                text);
  // Not one frame flown, not even the log begun.
  CHECK_FALSE(std::filesystem::exists(dir / "log.csv"));
}

TEST_CASE("an output folder's name is a path, never a command") {
  // Quotes, a command separator and a substitution in the name, passed as one argument.
  const auto base = out_dir("quoted");
  const auto dir = base / "a';touch INJECTED;'b \"c\" $(touch INJECTED2)";
  const pid_t pid = spawn_run(source / "data/scenarios/cruise.yaml", dir,
                              {"--duration", "1", "--fast", "--quiet"});
  CHECK(exit_status(pid) == 0);
  CHECK(std::filesystem::exists(dir / "motion.png"));
  CHECK(std::filesystem::exists(dir / "motion.svg"));
  CHECK(std::filesystem::file_size(dir / "motion.svg") > 10000);
  for (const char* made : {"INJECTED", "INJECTED2"}) {
    CHECK_FALSE(std::filesystem::exists(made));
    CHECK_FALSE(std::filesystem::exists(base / made));
  }
}

namespace {

// The scheduling policy of a process as the kernel reports it (proc(5): field 41 of
// /proc/PID/stat; 1 is SCHED_FIFO), and its locked memory (VmLck, kB).
int scheduling_policy(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (stat.rfind(')') == std::string::npos) return -1;          // gone
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // field 3 onwards
  std::string f;
  for (int i = 3; i <= 41 && fields >> f; ++i) {
    if (i == 41) return std::stoi(f);
  }
  return -1;
}
long locked_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// Whether this process holds a capability (capabilities(7): bit n of CapEff).
bool has_capability(int bit) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("CapEff:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> bit) & 1;
  }
  return false;
}

}  // namespace

TEST_CASE("--realtime runs the loop under SCHED_FIFO with its memory locked, or says why not") {
  const auto dir = out_dir("realtime");
  const pid_t pid = spawn_cruise(dir, {"--realtime", "--rt-priority", "20", "--duration", "3"});
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));  // in the frame loop
  const int policy = scheduling_policy(pid);
  const long locked = locked_kb(pid);
  // Parking and plotting come after the loop, at normal priority again.
  int after = policy;
  for (int i = 0; i < 100 && after == policy && policy == 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const int now = scheduling_policy(pid);
    if (now == -1) break;  // exited
    after = now;
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  const auto timing = summary(dir)["timing"];
  // A 40 Hz loop whose frames compute in well under a millisecond sleeps nearly all the
  // time: its CPU time is a small share of one core, though never zero.
  CHECK(timing["cpu_s"].get<double>() > 0.0);
  CHECK(timing["cpu_share"].get<double>() < 0.5);
  const auto sched = timing["scheduling"];
  // What the run reports is what the kernel saw, either way.
  CHECK((policy == 1) == (sched["policy"] == "SCHED_FIFO"));
  CHECK((locked > 0) == sched["memory_locked"].get<bool>());
  if (policy == 1) CHECK(sched["priority"] == 20);
  if (policy != 1 || locked <= 0) CHECK_FALSE(sched["problem"].get<std::string>().empty());
  if (policy == 1 && after != -1) CHECK(after == 0);  // SCHED_OTHER before it exits
  // With CAP_SYS_NICE (root, usually) SCHED_FIFO must take effect.
  if (has_capability(23)) CHECK(policy == 1);
}

TEST_CASE("a serial link that comes back goes on from the pose the servos held, smoothly") {
  // The cable is pulled while the roll is under way and plugged in again 2.5 s later: the
  // servos held their last targets meanwhile, while the platform's cue rolled on.
  aw::test::DeviceLink device;
  auto first = std::make_unique<aw::test::PtyPeer>();
  device.point_at(first->slave_path());
  const auto dir = out_dir("serial-back");
  const pid_t pid = spawn_run(source / "data/scenarios/roll.yaml", dir,
                              {"--duration", "10", "--quiet", "--serial", device.path()});
  std::vector<std::uint8_t> before, after;
  const auto read_for = [](aw::test::PtyPeer& peer, std::vector<std::uint8_t>& bytes,
                           std::chrono::milliseconds span, pid_t run) {
    const auto end = std::chrono::steady_clock::now() + span;
    int status = 0;
    while (std::chrono::steady_clock::now() < end &&
           (run == 0 || waitpid(run, &status, WNOHANG) == 0)) {
      const auto chunk = peer.read_all(std::chrono::milliseconds(20));
      bytes.insert(bytes.end(), chunk.begin(), chunk.end());
    }
    return status;
  };
  read_for(*first, before, std::chrono::milliseconds(5600), 0);  // the roll starts at 5 s
  // Unplugged: the device path leads nowhere first, so that the run's retries cannot open
  // the freed pseudo-terminal's number once another test's pty takes it.
  device.point_at("/nonexistent/aeroworks-unplugged");
  first.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  aw::test::PtyPeer second;
  device.point_at(second.slave_path());
  const int status = read_for(second, after, std::chrono::seconds(20), pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);

  const auto frames = [](const std::vector<std::uint8_t>& bytes) {
    std::vector<std::vector<int>> out;
    for (const auto& c : aw::test::decode_maestro(bytes).commands) {
      if (c.name == "set_multiple_targets") out.push_back(c.values);
    }
    return out;
  };
  const auto largest_step = [](const std::vector<std::vector<int>>& f, std::size_t from,
                               std::size_t to) {
    int most = 0;
    for (std::size_t k = from + 1; k < to; ++k) {
      for (std::size_t i = 0; i < 6; ++i) most = std::max(most, std::abs(f[k][i] - f[k - 1][i]));
    }
    return most;
  };
  const auto a = frames(before), b = frames(after);
  REQUIRE(a.size() > 40);
  REQUIRE(b.size() > 80);
  // From the pose the servos held the platform blends back into its cue, no faster than it
  // moved before the loss: the first frame after too (one the first peer was sent but did
  // not read before it closed is one frame of that motion).
  const int moving = largest_step(a, a.size() - 40, a.size());
  CHECK(moving > 5);  // it was rolling
  std::vector<std::vector<int>> join = {a.back()};
  join.insert(join.end(), b.begin(), b.begin() + 80);
  CHECK(largest_step(join, 0, join.size()) <= moving);
}

TEST_CASE("a Maestro first connected mid-run rises from the park pose, smoothly") {
  // The link appears only at 5.6 s, as the roll gets under way: the servos have heard
  // nothing of this run and stand where the last one parked them. The first targets they
  // are sent are the park pose's, and the platform rises from there into the cue.
  aw::test::DeviceLink device;
  device.point_at("/nonexistent/aeroworks-not-yet");
  const auto dir = out_dir("serial-late");
  const pid_t pid = spawn_run(source / "data/scenarios/roll.yaml", dir,
                              {"--duration", "10", "--quiet", "--serial", device.path()});
  std::this_thread::sleep_for(std::chrono::milliseconds(5600));
  aw::test::PtyPeer peer;
  device.point_at(peer.slave_path());
  std::vector<std::uint8_t> bytes;
  int status = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end && waitpid(pid, &status, WNOHANG) == 0) {
    const auto chunk = peer.read_all(std::chrono::milliseconds(20));
    bytes.insert(bytes.end(), chunk.begin(), chunk.end());
  }
  const auto chunk = peer.read_all(std::chrono::milliseconds(200));
  bytes.insert(bytes.end(), chunk.begin(), chunk.end());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::vector<std::vector<int>> f;
  for (const auto& c : aw::test::decode_maestro(bytes).commands) {
    if (c.name == "set_multiple_targets") f.push_back(c.values);
  }
  REQUIRE(f.size() > 200);
  // The run ends parked: its last frame is the park pose. The first is within a frame's
  // rise of it (20 quarter-microseconds, half a degree), where the cue it would have been
  // sent stands some 1600 away.
  for (std::size_t i = 0; i < 6; ++i) CHECK(std::abs(f.front()[i] - f.back()[i]) <= 20);
  // And it rises from rest: the rolling cue's own acceleration fades in, so the first
  // frames move the servos 1, then 3 to 5 quarter-microseconds (taken whole, the cue's
  // acceleration put them 2 to 8 off at once, then moved them 3 to 12).
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(std::abs(f[0][i] - f.back()[i]) <= 2);
    CHECK(std::abs(f[1][i] - f[0][i]) <= 7);
  }
  // The rise, heave first, into the rolling cue: within the platform's workspace and its
  // servos' speed and acceleration all the way, none of its frames limited.
  const auto events = summary(dir)["serial"]["events"];
  double connected_s = -1.0;
  for (const auto& e : events) {
    if (e["event"].get<std::string>().find(": connected") != std::string::npos)
      connected_s = e["t_s"].get<double>();
  }
  REQUIRE(connected_s > 5.0);
  const CsvTable log = read_csv(dir / "log.csv");
  CHECK(max_of(window(log, "pose_limited", connected_s, connected_s + 3.0)) == 0.0);
  CHECK(max_of(window(log, "rate_limited", connected_s, connected_s + 3.0)) == 0.0);
  CHECK(std::abs(f[60][1] - f.front()[1]) > 100);  // and it did rise
}

TEST_CASE("error bits the Maestro reports are said once each and listed in the summary") {
  PtyPeer peer(0x0010 | 0x0002);  // serial_protocol and serial_overrun, at every Get Errors
  const auto dir = out_dir("serial-errors");
  const auto err = dir / "err.txt";
  REQUIRE(run_aeroworks((source / "data/scenarios/cruise.yaml").string() +
                        " --duration 1 --serial " + peer.device() + " --out " + dir.string() +
                        " 2>" + err.string()) == 0);
  peer.stop();
  const auto serial = summary(dir)["serial"];
  // Get Errors goes out every 0.5 s over the 1 s and the park, each answered.
  CHECK(serial["error_reports"].get<int>() >= 3);
  CHECK(serial["errors_seen"] == nlohmann::json({"serial_overrun", "serial_protocol"}));
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string said = "serial " + peer.device() + ": the Maestro reports ";
  CHECK_MESSAGE(text.find(said + "serial_overrun, serial_protocol") != std::string::npos, text);
  CHECK(text.find(said) == text.rfind(said));  // once, not at every reply
}

TEST_CASE("a stalled serial link: every frame counted as sent arrives whole") {
  // At 1000 Hz the first 2.5 s are 2500 frames of 15 bytes, beyond the 20 KiB or so a
  // pseudo-terminal holds unread: some frames go out part-way and are finished later,
  // others are dropped.
  PtyPeer peer(0, std::chrono::milliseconds(2500));
  const auto dir = out_dir("serial-stall");
  REQUIRE(run_aeroworks((source / "data/scenarios/roll.yaml").string() +
                        " --duration 1 --rate 1000 --serial " + peer.device() + " --out " +
                        dir.string()) == 0);
  const auto decoded = aw::test::decode_maestro(peer.stop());
  CHECK(decoded.errors.empty());  // no frame cut or mixed into another
  const auto frames = std::count_if(decoded.commands.begin(), decoded.commands.end(),
                                    [](const auto& c) { return c.name == "set_multiple_targets"; });
  const auto serial = summary(dir)["serial"];
  CHECK(serial["frames_dropped"].get<long>() > 0);  // the stall did fill the link
  CHECK(serial["frames_sent"].get<long>() == frames);
  CHECK(serial["frames_sent"].get<long>() + serial["frames_dropped"].get<long>() ==
        summary(dir)["frames"].get<long>());
  // The stall is said, and costs the loop one wait for room, not one a frame: at 1000 Hz
  // the 5 ms wait is cut to none (a quarter of a frame), and real time is kept.
  CHECK(serial["stalls"].get<long>() >= 1);
  const auto& events = serial["events"];
  CHECK(std::any_of(events.begin(), events.end(), [](const auto& e) {
    return e["event"].template get<std::string>().find("takes no data") != std::string::npos;
  }));
  CHECK(summary(dir)["timing"]["overruns"].get<long>() < 400);
  // Drained, the platform goes on from the last targets that got through: the frames the
  // peer received never step further than the rise and park themselves do.
  std::vector<std::vector<int>> f;
  for (const auto& c : decoded.commands) {
    if (c.name == "set_multiple_targets") f.push_back(c.values);
  }
  REQUIRE(f.size() > 100);
  int most = 0;
  for (std::size_t k = 1; k < f.size(); ++k) {
    for (std::size_t i = 0; i < 6; ++i) most = std::max(most, std::abs(f[k][i] - f[k - 1][i]));
  }
  // The servos' speed limit, 428.6 deg/s at 40 quarter-microseconds a degree, is 17.1 a
  // frame at 1000 Hz; the first frame after the stall once jumped 302.
  CHECK(most <= 18);
}

TEST_CASE("a link that drains too slowly: each frame that gets through goes on from the last") {
  // 100 bytes every 50 ms against 15 bytes a frame at 1000 Hz: after the pty's buffer has
  // filled, one frame in seven or so gets through, the others are refused. Each that does
  // goes on from the last that did, not from where the cue has got to meanwhile.
  PtyPeer peer(0, std::chrono::milliseconds(0), 100);
  const auto dir = out_dir("serial-trickle");
  REQUIRE(run_aeroworks((source / "data/scenarios/roll.yaml").string() +
                        " --duration 3 --rate 1000 --serial " + peer.device() + " --out " +
                        dir.string()) == 0);
  const auto decoded = aw::test::decode_maestro(peer.stop());
  CHECK(decoded.errors.empty());
  std::vector<std::vector<int>> f;
  for (const auto& c : decoded.commands) {
    if (c.name == "set_multiple_targets") f.push_back(c.values);
  }
  REQUIRE(f.size() > 100);
  CHECK(summary(dir)["serial"]["frames_dropped"].get<long>() > 0);  // it did refuse frames
  int most = 0;
  for (std::size_t k = 1; k < f.size(); ++k) {
    for (std::size_t i = 0; i < 6; ++i) most = std::max(most, std::abs(f[k][i] - f[k - 1][i]));
  }
  CHECK(most <= 18);  // the servos' speed limit a frame, as above
  CHECK(summary(dir)["parked"] == true);
}

TEST_CASE("an empty --serial device is refused, not taken for no link") {
  const auto dir = out_dir("serial-empty");
  CHECK(run_aeroworks((source / "data/scenarios/cruise.yaml").string() +
                      " --duration 1 --serial '' --out " + dir.string() + " 2>/dev/null") != 0);
  CHECK_FALSE(std::filesystem::exists(dir / "log.csv"));
}

TEST_CASE("--serial with --fast is refused before the first frame") {
  const auto dir = out_dir("serial-fast");
  const auto err = dir / "err.txt";
  PtyPeer peer;
  const int rc =
      run_aeroworks((source / "data/scenarios/cruise.yaml").string() + " --fast --serial " +
                    peer.device() + " --out " + dir.string() + " 2>" + err.string());
  CHECK(peer.stop().empty());  // not one byte to the servos
  CHECK(rc != 0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK_MESSAGE(text.find("--serial: real servos move in real time") != std::string::npos, text);
  CHECK_FALSE(std::filesystem::exists(dir / "log.csv"));
}

TEST_CASE("--source dds-motion with --fast is refused before the first frame") {
  const auto dir = out_dir("dds-motion-fast");
  const auto err = dir / "err.txt";
  const int rc =
      run_aeroworks((source / "data/scenarios/cruise.yaml").string() +
                    " --fast --source dds-motion --out " + dir.string() + " 2>" + err.string());
  CHECK(rc != 0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK_MESSAGE(
      text.find("--source: an outside simulator's cue comes in real time") != std::string::npos,
      text);
  CHECK_FALSE(std::filesystem::exists(dir / "log.csv"));
}

TEST_CASE("a serial port that cannot be opened is named with the reason, and the run goes on") {
  const auto dir = out_dir("no-serial");
  REQUIRE(run_aeroworks((source / "data/scenarios/cruise.yaml").string() +
                        " --duration 0.1 --serial /dev/aeroworks-no-such-port --out " +
                        dir.string()) == 0);
  const auto serial = summary(dir)["serial"];
  REQUIRE(serial["events"].size() >= 1);
  CHECK(serial["events"][0]["event"].get<std::string>() ==
        "serial /dev/aeroworks-no-such-port: open /dev/aeroworks-no-such-port: No such file or "
        "directory; retrying");
  CHECK(serial["frames_sent"] == 0);
  CHECK(serial["connected_at_end"] == false);
}

namespace {

// The cruise's setup with its cue from outside (as under --source dds-motion), engaged, and
// a 2 m/s^2 surge onset to give it.
struct OutsideCruise {
  aw::apps::Simulator sim{
      aw::apps::load_run_setup(aw::apps::load_scenario(source / "data/scenarios/cruise.yaml"))};
  aw::apps::ExternalCue cue;
  OutsideCruise() {
    sim.engage();
    cue.f_head_b_mps2 = {2.0, 0.0, -aw::units::g0};
  }
};

}  // namespace

TEST_CASE("an outside simulator's pause holds the platform and shows as paused") {
  // The surge paused from 4 to 5 s (after the 3 s rise from park). While paused the
  // washout holds its output and the frame says paused, as the status line, the log and
  // SimStatus then do.
  OutsideCruise outside;
  aw::apps::Simulator& sim = outside.sim;
  aw::apps::ExternalCue& cue = outside.cue;
  const double dt = sim.dt_s();
  double x_at_pause = 0.0;
  int paused_frames = 0, moved_while_paused = 0, paused_outside = 0;
  for (int k = 0; k * dt < 6.0; ++k) {
    const double t = k * dt;
    cue.paused = t >= 4.0 && t < 5.0;
    const aw::apps::FrameOutput& f = sim.frame(aw::aircraft::ControlInputs{}, cue);
    if (cue.paused) {
      ++paused_frames;
      if (paused_frames == 1) x_at_pause = f.washout.pose.p_w_m.x();
      if (f.washout.pose.p_w_m.x() != x_at_pause) ++moved_while_paused;
      CHECK(f.paused);
      CHECK(f.motion == aw::apps::MotionState::paused);  // the supervisor holds too
    } else if (f.paused) {
      ++paused_outside;
    } else if (t > 3.1 && (t < 4.0 || t > 5.5 - dt / 2)) {
      CHECK(f.motion == aw::apps::MotionState::running);
    } else if (t > 3.1 && t < 5.5 - 1.5 * dt) {
      // The platform moved when the pause came: braked to a hold past the frozen cue, it
      // blends back into the cue over pause_s (apps/motion_supervisor.hpp).
      CHECK(f.motion == aw::apps::MotionState::engaging);
    }
  }
  CHECK(paused_frames == 40);
  CHECK(moved_while_paused == 0);
  CHECK(paused_outside == 0);

  // The run's own pause outlasting the outside one keeps the platform held.
  sim.pause();
  cue.paused = true;
  sim.frame(aw::aircraft::ControlInputs{}, cue);
  cue.paused = false;
  CHECK(sim.frame(aw::aircraft::ControlInputs{}, cue).motion == aw::apps::MotionState::paused);
  sim.resume();
  CHECK(sim.frame(aw::aircraft::ControlInputs{}, cue).motion != aw::apps::MotionState::paused);
}

TEST_CASE("an outside simulator back after a washout starts from the neutral cue") {
  // A 2 m/s^2 surge from outside long enough to tilt the platform nose up; the source is
  // lost (held, then washed out to neutral) and comes back decelerating at 2 m/s^2. The
  // deceleration's cue is nose down from the first frame back: the held sample's tilt,
  // kept by the washout through the loss, must not pitch the platform nose up first.
  OutsideCruise outside;
  aw::apps::Simulator& sim = outside.sim;
  aw::apps::ExternalCue& cue = outside.cue;
  const double dt = sim.dt_s();
  double pitch_before_loss = 0.0;
  int k = 0;
  for (; k * dt < 8.0; ++k) pitch_before_loss = sim.frame({}, cue).head_request.pitch_rad;
  CHECK(pitch_before_loss > 1.0 * aw::units::deg);
  sim.input_lost();
  for (; k * dt < 12.0; ++k) sim.frame({}, cue);              // the last sample held meanwhile
  CHECK(std::abs(sim.last().head_request.pitch_rad) < 1e-9);  // washed out to neutral
  sim.input_restored();
  cue.f_head_b_mps2 = {-2.0, 0.0, -aw::units::g0};
  double highest = -1.0, lowest = 1.0;
  for (; k * dt < 16.0; ++k) {
    const double pitch = sim.frame({}, cue).head_request.pitch_rad;
    highest = std::max(highest, pitch);
    lowest = std::min(lowest, pitch);
  }
  CHECK(highest < 1e-9);
  CHECK(lowest < -1.0 * aw::units::deg);
}

TEST_CASE("a park begun while the platform moves carries its velocity, not a dead stop") {
  // A surge onset at 3.2 s, after the 3 s rise, moves the platform forward; the park comes
  // 0.4 s later, while it moves.
  OutsideCruise outside;
  aw::apps::Simulator& sim = outside.sim;
  const double dt = sim.dt_s();
  const Eigen::Vector3d onset = outside.cue.f_head_b_mps2;
  std::vector<double> x;  // the platform centre's x, commanded, a frame each
  for (int k = 0; k * dt < 3.6; ++k) {
    outside.cue.f_head_b_mps2 = k * dt < 3.2 ? Eigen::Vector3d(0.0, 0.0, -aw::units::g0) : onset;
    x.push_back(sim.frame({}, outside.cue).command.pose.p_w_m.x());
  }
  const double v_before = (x.back() - x[x.size() - 2]) / dt;
  REQUIRE(std::abs(v_before) > 0.01);  // m/s: it does move
  sim.park();
  double max_dv = 0.0, v = v_before;
  int frames = 0;
  while (!sim.parked() && frames < 400) {
    x.push_back(sim.frame({}, outside.cue).command.pose.p_w_m.x());
    const double nv = (x.back() - x[x.size() - 2]) / dt;
    if (frames == 0) CHECK(std::abs(nv - v_before) < 0.1 * std::abs(v_before));
    max_dv = std::max(max_dv, std::abs(nv - v));
    v = nv;
    ++frames;
  }
  CHECK(sim.parked());
  CAPTURE(v_before);
  // Stopping dead is a change of the whole of v_before in one frame. The park's brake term
  // decelerates at 2 k v0 / T = 4 v0 per second at most (apps/motion_supervisor.hpp), a
  // tenth of v0 a frame at 40 Hz; the smooth-step towards the park pose adds its share.
  CHECK(max_dv < 0.2 * std::abs(v_before));
  CHECK(sim.limiter().rate_limited_frames == 0);
}
