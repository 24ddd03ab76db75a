// The landing and the high-frequency vibrations of thesis 8.7.3 and 8.7.2, flown by the real
// aeroworks executable and asserted on the log it writes: what the aircraft does (a
// stabilised approach, a gentle touchdown, a stop) and what the washout makes of it.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "apps/csv_log.hpp"
#include "tests/apps/run_log_support.hpp"

using aw::apps::CsvTable;
using aw::apps::read_csv;
using namespace aw::apps::testing;

namespace {

const std::filesystem::path source = AW_SOURCE_DIR;
constexpr double g = 9.80665;

CsvTable fly(const std::filesystem::path& scenario, const std::filesystem::path& dir,
             const std::string& extra = "") {
  const std::string cmd = std::string("\"") + AW_AEROWORKS + "\" run " + scenario.string() +
                          " --fast --quiet --out " + dir.string() + " " + extra;
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  REQUIRE(WEXITSTATUS(rc) == 0);
  return read_csv(dir / "log.csv");
}

double range_of(const std::vector<double>& v) {
  return max_of(v) - min_of(v);
}
double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// High-frequency content: the RMS of the second difference. Its gain is
// (2 sin(pi f / f_s))^2, so a constant or a ramp gives zero and content near a few hertz
// counts about (2 pi f / f_s)^2 times its amplitude.
double high_frequency(const std::vector<double>& v) {
  double s = 0.0;
  for (std::size_t i = 2; i < v.size(); ++i) {
    const double d2 = v[i] - 2.0 * v[i - 1] + v[i - 2];
    s += d2 * d2;
  }
  return std::sqrt(s / static_cast<double>(v.size() - 2));
}

// A copy of a shipped scenario beside the run's output without the lines holding any of
// `drop`.
std::filesystem::path variant(const std::string& name, const std::filesystem::path& dir,
                              const std::vector<std::string>& drop) {
  return scenario_copy(name, dir / ("variant-" + name), [&](std::string& text) {
    std::istringstream in(text);
    std::string kept, line;
    while (std::getline(in, line)) {
      const bool dropped = std::any_of(drop.begin(), drop.end(), [&](const std::string& d) {
        return line.find(d) != std::string::npos;
      });
      if (!dropped) kept += line + "\n";
    }
    text = kept;
  });
}

}  // namespace

TEST_CASE("landing: a heave cue at touchdown, a forward tilt under braking, a stop, no limit") {
  const auto dir = out_dir("landing");
  const CsvTable log = fly(source / "data/scenarios/landing.yaml", dir);
  const std::size_t t = log.index("t_s"), h = log.index("h_agl_m"), vd = log.index("vd_mps");

  // A stabilised approach at 29 m/s on the 3 deg glide path: sink rate V sin(3 deg).
  const double sink = 29.0 * std::sin(3.0 * std::numbers::pi / 180.0);
  CHECK(max_of(window(log, "vd_mps", 2.0, 8.0)) < sink + 0.1);
  CHECK(min_of(window(log, "vd_mps", 2.0, 8.0)) > sink - 0.1);
  CHECK(range_of(window(log, "airspeed_mps", 2.0, 8.0)) < 0.5);

  // Touchdown: the CG comes within 10 cm of its height at rest on the runway (the main
  // wheels are 1.05 m below it; the tyres deflect about 5 cm under the weight).
  const double h_rest = log.rows.back()[h];
  const auto td = std::find_if(log.rows.begin(), log.rows.end(),
                               [&](const auto& r) { return r[h] < h_rest + 0.1; });
  REQUIRE(td != log.rows.end());
  const double t_td = (*td)[t];
  CAPTURE(t_td);
  CHECK((*td)[log.index("pitch_deg")] > 2.0);  // nose up: the mains touch first
  // The flare arrested the sink: well under the 7 ft/s (2.13 m/s) limit descent velocity of
  // the landing-gear rules (CS-23.473, ASTM F2245), and no ground impact froze the run.
  CHECK(max_of(window(log, "vd_mps", t_td - 0.5, t_td)) < 0.5 * 2.13);
  CHECK((*td)[vd] > 0.0);  // still descending onto the runway: no float above it
  CHECK(max_of(window(log, "frozen", 0.0, 1e9)) == 0.0);

  // The heave cue: the specific force at the head jumps at touchdown, far beyond anything on
  // the stabilised approach, and the platform's heave answers it.
  const auto approach_fz = window(log, "fz_head_mps2", 2.0, 8.0);
  const auto touchdown_fz = window(log, "fz_head_mps2", t_td - 0.3, t_td + 1.0);
  CHECK(range_of(touchdown_fz) > 1.0);
  CHECK(range_of(touchdown_fz) > 20.0 * range_of(approach_fz));
  const auto approach_z = window(log, "plat_z_m", 4.0, 8.0);
  const auto touchdown_z = window(log, "plat_z_m", t_td - 0.3, t_td + 1.0);
  CHECK(range_of(touchdown_z) > 1e-3);
  CHECK(range_of(touchdown_z) > 20.0 * range_of(approach_z));

  // Braking (full brakes from 22.5 s): a sustained deceleration, and the platform tilts
  // forward, nose down, so that the pilot leans into the harness.
  CHECK(max_of(window(log, "fx_head_mps2", 23.0, 27.0)) < -2.5);
  CHECK(max_of(window(log, "wo_tilt_pitch_deg", 23.0, 27.0)) < -3.0);
  CHECK(max_of(window(log, "plat_pitch_deg", 23.0, 27.0)) < -2.0);

  // Ends slow on the runway, and the platform never reached a limit.
  const auto& last = log.rows.back();
  CHECK(std::hypot(last[log.index("vn_mps")], last[log.index("ve_mps")]) < 1.0);
  CHECK(h_rest < 1.05);
  CHECK(max_of(window(log, "out_of_range", 0.0, 1e9)) == 0.0);
}

TEST_CASE("vibrations: runway rumble and turbulence reach heave and surge, not the tilt") {
  const auto dir = out_dir("vibrations");
  const CsvTable rough = fly(source / "data/scenarios/vibrations.yaml", dir / "rough");
  // The same take-off on a smooth runway in still air.
  const auto calm_file = variant("vibrations.yaml", dir, {"runway:", "event: turbulence"});
  const CsvTable calm = fly(calm_file, dir / "calm");
  CHECK(max_of(window(rough, "out_of_range", 0.0, 1e9)) == 0.0);

  // Ground roll (8-20 s) on the bumps, then the climb (37-45 s) in turbulence.
  for (const auto& [t0, t1] : {std::pair{8.0, 20.0}, std::pair{37.0, 45.0}}) {
    CAPTURE(t0);
    for (const char* c : {"fz_head_mps2", "fx_head_mps2", "plat_z_m", "plat_x_m"}) {
      CAPTURE(c);
      CHECK(high_frequency(window(rough, c, t0, t1)) >
            10.0 * high_frequency(window(calm, c, t0, t1)));
    }
    // Stronger in heave than in surge (thesis 8.7.2).
    CHECK(high_frequency(window(rough, "fz_head_mps2", t0, t1)) >
          high_frequency(window(rough, "fx_head_mps2", t0, t1)));
    // The tilt channel: behind its low-pass filter and rate limit, the specific force its
    // angle stands for (g times the angle) carries under 5 % of the high-frequency surge
    // that the tilt's 0.6 scale would pass, and its mean does not move by a degree.
    const auto tilt = window(rough, "wo_tilt_pitch_deg", t0, t1);
    const double tilt_hf_mps2 = g * high_frequency(tilt) * std::numbers::pi / 180.0;
    CHECK(tilt_hf_mps2 < 0.05 * 0.6 * high_frequency(window(rough, "fx_head_mps2", t0, t1)));
    CHECK(std::abs(mean_of(tilt) - mean_of(window(calm, "wo_tilt_pitch_deg", t0, t1))) < 1.0);
  }
}

TEST_CASE("the take-offs at their 40 Hz fly as they do at tolerances a thousand times tighter") {
  // The SportStar integrates at rtol 1e-5, atol 1e-4. Its take-offs at the scenarios' own
  // frame rate must agree with the same runs at 1e-9, which converge: the brake release's
  // pitch-up (where a Jacobian of the braked tyres once held the aircraft on its brakes
  // 50 ms too long and doubled it), the lift-off, and heading and height before the
  // turbulence (where Jacobians kept across the rough runway's lift-offs, stiff with the
  // tyres that had left the ground, turned the heading 0.4 deg by 35 s; BDF going on
  // through a lift-off with the Jacobian it had, 0.24 deg).
  const auto dir = out_dir("convergence");
  const std::filesystem::path tight = dir / "sportstar-tight.yaml";
  {
    std::ifstream in(source / "data/aircraft/sportstar.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    replace_once(text, "rtol: 1.0e-5, atol: 1.0e-4", "rtol: 1.0e-9, atol: 1.0e-9");
    std::filesystem::create_directories(dir);
    std::ofstream(tight) << text;
  }
  for (const std::string name : {"takeoff.yaml", "vibrations.yaml"}) {
    CAPTURE(name);
    const auto scenario = source / "data/scenarios" / name;
    const CsvTable shipped = fly(scenario, dir / ("shipped-" + name));
    const CsvTable converged =
        fly(scenario, dir / ("tight-" + name), "--aircraft " + tight.string());
    const auto peak_q = [](const CsvTable& log) {
      const auto q = window(log, "q_dps", 5.0, 6.0);
      return std::max(max_of(q), -min_of(q));
    };
    CHECK(peak_q(shipped) == doctest::Approx(peak_q(converged)).epsilon(0.02).scale(0));
    const auto lift_off_s = [](const CsvTable& log) {
      const double h_ground = window(log, "h_agl_m", 4.0, 5.0).back();
      const std::size_t t = log.index("t_s"), h = log.index("h_agl_m");
      for (const auto& r : log.rows) {
        if (r[t] > 15.0 && r[h] > h_ground + 0.3) return r[t];
      }
      return 1e9;
    };
    CHECK(std::abs(lift_off_s(shipped) - lift_off_s(converged)) < 0.06);
    const auto at_34 = [](const CsvTable& log, const char* c) {
      return window(log, c, 33.95, 34.05).front();
    };
    // The rough runway's lift-offs without a fresh Jacobian: 0.24 deg and 0.11 m off.
    CHECK(std::abs(at_34(shipped, "heading_deg") - at_34(converged, "heading_deg")) < 0.1);
    CHECK(std::abs(at_34(shipped, "alt_m") - at_34(converged, "alt_m")) < 0.07);
  }
}
