#include <doctest/doctest.h>

#include <string>

#include "cueing/washout_params.hpp"
#include "washout_fixtures.hpp"

using namespace aw::cueing;
using aw::cueing::test::washout_params;
using aw::cueing::test::washout_yaml;

namespace {

// The error message of loading `yaml` at `fs` Hz, or "" when it loads.
std::string error_of(const std::string& yaml, double fs = 40.0) {
  try {
    washout_params(yaml, fs);
  } catch (const aw::YamlError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// Replaces the filter of the channel whose line begins with `line_start` (fixture lines read
// "  name: {scale: ..., high_pass: {...}}") by `filter`.
std::string with_filter(std::string text, const std::string& line_start,
                        const std::string& filter) {
  const auto line = text.find(line_start);
  REQUIRE(line != std::string::npos);
  const auto end = text.find('\n', line);
  const auto pass = text.find("_pass: ", line);
  REQUIRE(pass < end);
  const auto from = pass + 7;
  return text.replace(from, end - 1 - from, filter);
}

// The line (1-based) of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

}  // namespace

TEST_CASE("a valid set loads with its units converted to SI") {
  const WashoutParams p = washout_params(washout_yaml(3));
  CHECK(p.sample_rate_hz == 40.0);
  CHECK(p.tilt_rate_limit_radps == doctest::Approx(3.0 * 3.14159265358979 / 180.0));
  CHECK(p.rotational[0].limit == doctest::Approx(100.0 * 3.14159265358979 / 180.0));
  CHECK(p.translational[2].limit == 20.0);
  CHECK(zeros_at_dc(p.translational_high_pass[0]) == 3);
}

TEST_CASE("bad washout files are rejected naming file, line and key") {
  const std::string good = washout_yaml(3);
  SUBCASE("an unknown key") {
    const std::string bad =
        replaced(good, "  x: {scale: 1, limit_mps2: 20,", "  x: {scale: 1, limit_mps: 20,");
    const std::string e = error_of(bad);
    CHECK(e.find("test.yaml:2: translational.x.") != std::string::npos);
  }
  SUBCASE("a first-order translational high-pass would let the position drift") {
    const std::string bad = replaced(good, "order: 3", "order: 1");
    const std::string e = error_of(replaced(bad, ", zeta: 1.0, omega_b_radps: 0.5", ""));
    CHECK(e.find("test.yaml:2: translational.x.high_pass: ") != std::string::npos);
    CHECK(e.find("two zeros at DC") != std::string::npos);
  }
  SUBCASE("unstable raw coefficients") {
    const std::string bad =
        "design_sample_rate_hz: 40\n" +
        with_filter(good, "  roll:", "{type: coefficients, b: [1, -1], a: [1, -1.05]}");
    const std::string e = error_of(bad);
    const int line = line_of(bad, "roll:");
    CHECK(e.find("test.yaml:" + std::to_string(line) + ": rotational.roll.high_pass: ") !=
          std::string::npos);
    CHECK(e.find("unstable") != std::string::npos);
  }
  SUBCASE("a FIR filter without the sample rate it was designed for") {
    const std::string bad = with_filter(good, "  yaw:", "{type: fir, order: 9, cutoff_hz: 1}");
    const std::string e = error_of(bad);
    CHECK(e.find("rotational.yaw.high_pass.type: ") != std::string::npos);
    CHECK(e.find("design_sample_rate_hz") != std::string::npos);
  }
  SUBCASE("a set designed for 40 Hz run at 60 Hz") {
    const std::string e = error_of("design_sample_rate_hz: 40\n" + good, 60.0);
    CHECK(e.find("test.yaml:1: design_sample_rate_hz: ") != std::string::npos);
    CHECK(e.find("designed for 40 Hz") != std::string::npos);
    CHECK(error_of("design_sample_rate_hz: 40\n" + good, 40.0).empty());
  }
  SUBCASE("a break frequency too high for the sample rate") {
    const std::string bad = replaced(good, "omega_n_radps: 5.0", "omega_n_radps: 70");
    const std::string e = error_of(bad, 40.0);
    CHECK(e.find("tilt.x.low_pass.omega_n_radps: ") != std::string::npos);
    CHECK(error_of(bad, 200.0).empty());  // fine at a higher rate
  }
  SUBCASE("a damping ratio outside [0.05, 10], negative included") {
    for (const char* zeta : {"-0.2", "1e-12", "0.049", "10.01", "1e12"}) {
      CAPTURE(zeta);
      CHECK(error_of(replaced(good, "zeta: 1.0", std::string("zeta: ") + zeta)) ==
            "test.yaml:2: translational.x.high_pass.zeta: must lie in [0.05, 10] (got " +
                std::string(zeta == std::string("1e-12")  ? "1e-12"
                            : zeta == std::string("1e12") ? "1e+12"
                                                          : zeta) +
                ")");
    }
    CHECK(error_of(replaced(good, "zeta: 1.0", "zeta: 0.05")).empty());
    CHECK(error_of(replaced(good, "zeta: 1.0", "zeta: 10")).empty());
  }
  SUBCASE("a filter type given the keys of another names the type and the stray key") {
    const std::string bad =
        replaced(good, "{type: prototype, order: 3,", "{type: butterworth, order: 3,");
    CHECK(error_of(bad) ==
          "test.yaml:2: translational.x.high_pass.type: a butterworth filter takes order, "
          "cutoff_radps; 'omega_n_radps' is not one of them (filter types: prototype, "
          "butterworth, fir or coefficients)");
    CHECK(error_of(with_filter(good, "  yaw:", "{type: butterworth, order: 2, cutoff_radps: 1}"))
              .empty());
  }
  SUBCASE("an unknown filter type names the key type and the known types") {
    CHECK(error_of(with_filter(good, "  yaw:", "{type: chebyshev, order: 2, cutoff_radps: 1}")) ==
          "test.yaml:" + std::to_string(line_of(good, "  yaw:")) +
              ": rotational.yaw.high_pass.type: unknown filter type 'chebyshev' (expected "
              "prototype, butterworth, fir or coefficients)");
  }
  SUBCASE("a misspelt channel or section is named, not reported as the one missing") {
    // U+1E8B (x with a dot above) in place of x.
    CHECK(error_of(replaced(good, "  x: {scale: 1, limit_mps2: 20,",
                            "  \xe1\xba\x8b: {scale: 1, limit_mps2: 20,")) ==
          "test.yaml:2: translational.\xe1\xba\x8b: unknown key (expected x, y, z)");
    CHECK(error_of(replaced(good, "rotational:", "rotationnal:")) ==
          "test.yaml:" + std::to_string(line_of(good, "rotational:")) +
              ": rotationnal: unknown key (expected design_sample_rate_hz, gravity_mps2, "
              "integrator, translational, tilt, rotational, perception)");
    CHECK(error_of(replaced(good, "  x: {scale: 1, limit_mps2: 20,",
                            "  x: {scale: 1, limit_mps: 20,")) ==
          "test.yaml:2: translational.x.limit_mps: unknown key (expected scale, limit_mps2, "
          "high_pass)");
  }
  SUBCASE("a tilt low-pass that does not pass DC") {
    const std::string bad =
        "design_sample_rate_hz: 40\n" +
        with_filter(good, "  x: {scale: 1.0", "{type: coefficients, b: [0.1], a: [1, -0.8]}");
    const std::string e = error_of(bad);
    CAPTURE(e);
    CHECK(e.find("tilt.x.low_pass: the tilt low-pass must have unit DC gain") != std::string::npos);
  }
  SUBCASE("a missing section, a tilt limit out of range, NaN") {
    CHECK(error_of("tilt: {}\n").find("translational: required section is missing") !=
          std::string::npos);
    CHECK(error_of(replaced(good, "angle_limit_deg: 20", "angle_limit_deg: 45"))
              .find("tilt.angle_limit_deg: must lie in [0, 30]") != std::string::npos);
    CHECK(error_of(replaced(good, "rate_limit_degps: 3", "rate_limit_degps: .nan"))
              .find("tilt.rate_limit_degps: must be a finite number") != std::string::npos);
  }
  SUBCASE("an unsupported frame rate") {
    CHECK(error_of(good, 0.0).find("supported rates") != std::string::npos);
  }
}
