#include "cueing/washout_params.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/units.hpp"
#include "cueing/filter_design.hpp"

namespace aw::cueing {

namespace {

struct LoadContext {
  double fs = 40.0;
  bool has_design_rate = false;
};

// A prototype frequency must lie below fs/4: the bilinear map is badly warped above it and
// undefined at Nyquist.
double frequency_key(const YamlMap& m, std::string_view key, const LoadContext& ctx) {
  const double w = m.positive(key);
  const double w_max = 2.0 * std::numbers::pi * ctx.fs / 4.0;
  if (w >= w_max) {
    m.fail(key, format_number(w) + " rad/s is not below a quarter of the " + format_number(ctx.fs) +
                    " Hz sample rate (" + format_number(w_max) + " rad/s)");
  }
  return w;
}

// Damping ratios of washout filters lie near 0.5..1 (Reid & Nahon use 1). Below 0.05 the
// second-order resonance peaks at 1/(2 zeta) = 10 (+20 dB) and the platform rings; above
// 10 the poles split by a factor of about 4 zeta^2 = 400 and the filter is no longer the
// second order its omega_n describes. Either end is a typo, not a design.
constexpr double min_zeta = 0.05;
constexpr double max_zeta = 10.0;

// The filter types and the keys each takes besides `type` (unused slots empty).
struct FilterType {
  std::string_view name;
  std::array<std::string_view, 4> keys;
};
constexpr std::array<FilterType, 4> filter_types = {{
    {"prototype", {"order", "omega_n_radps", "zeta", "omega_b_radps"}},
    {"butterworth", {"order", "cutoff_radps", "", ""}},
    {"fir", {"order", "cutoff_hz", "", ""}},
    {"coefficients", {"b", "a", "", ""}},
}};
constexpr std::string_view filter_type_list = "prototype, butterworth, fir or coefficients";

// The type must be known, and every other key one that type takes: a prototype's keys
// under `type: butterworth` are named as such, not as a missing cutoff_radps.
void check_filter_keys(const YamlMap& m, const std::string& type) {
  const FilterType* known = nullptr;
  for (const FilterType& t : filter_types) {
    if (t.name == type) known = &t;
  }
  if (!known) {
    m.fail("type",
           "unknown filter type '" + type + "' (expected " + std::string(filter_type_list) + ")");
  }
  std::string takes;
  for (const std::string_view k : known->keys) {
    if (!k.empty()) takes += (takes.empty() ? "" : ", ") + std::string(k);
  }
  for (const std::string& key : m.keys()) {
    if (key == "type") continue;
    bool taken = false;
    for (const std::string_view k : known->keys) taken = taken || (!k.empty() && k == key);
    if (!taken) {
      m.fail("type", "a " + type + " filter takes " + takes + "; '" + key +
                         "' is not one of them (filter types: " + std::string(filter_type_list) +
                         ")");
    }
  }
}

FilterCascade design_filter(const YamlMap& m, FilterBand band, const LoadContext& ctx) {
  const auto type = m.get<std::string>("type");
  check_filter_keys(m, type);
  FilterCascade f;
  if (type == "prototype") {
    const int order = m.get<int>("order");
    if (order < 1 || order > 3) m.fail("order", "prototype order must be 1, 2 or 3");
    const double wn = frequency_key(m, "omega_n_radps", ctx);
    const double zeta = order >= 2 ? m.in_range("zeta", min_zeta, max_zeta) : 0.0;
    const double wb = order == 3 ? frequency_key(m, "omega_b_radps", ctx) : 0.0;
    f = washout_filter(band, order, wn, zeta, wb, ctx.fs);
  } else if (type == "butterworth") {
    const int order = m.get<int>("order");
    if (order < 1 || order > 8) m.fail("order", "Butterworth order must be 1..8");
    f = butterworth(band, order, frequency_key(m, "cutoff_radps", ctx), ctx.fs);
  } else if (type == "fir" || type == "coefficients") {
    if (!ctx.has_design_rate) {
      m.fail("type",
             "a " + type + " filter is designed for one sample rate: set design_sample_rate_hz");
    }
    if (type == "fir") {
      const int order = m.get<int>("order");
      if (order < 1 || order > 256) m.fail("order", "FIR order must be 1..256");
      const double fc = m.positive("cutoff_hz");
      if (fc >= ctx.fs / 2.0) m.fail("cutoff_hz", "must be below half the sample rate");
      f.stages.push_back(fir_windowed_sinc(band, order, fc, ctx.fs));
    } else {
      FilterCoefficients c{m.numbers("b"), m.numbers("a")};
      if (c.b.empty()) m.fail("b", "needs at least one coefficient");
      if (c.a.empty() || c.a[0] == 0.0) m.fail("a", "needs a0 != 0");
      f.stages.push_back(normalised(std::move(c)));
    }
  }
  return f;
}

FilterCascade read_filter(const YamlMap& m, FilterBand band, const LoadContext& ctx) {
  FilterCascade f;
  try {
    f = design_filter(m, band, ctx);
  } catch (const std::invalid_argument& e) {
    m.fail(e.what());
  }
  m.finish();
  if (!is_stable(f)) m.fail("this filter is unstable (a pole on or outside the unit circle)");
  return f;
}

ChannelGain read_gain(const YamlMap& m, std::string_view limit_key, double limit_unit) {
  ChannelGain g;
  g.scale = m.in_range("scale", 0.0, 10.0);
  g.limit = m.positive(limit_key) * limit_unit;
  return g;
}

void require_dc_zeros(const YamlMap& channel, const FilterCascade& f, int needed,
                      const std::string& why) {
  if (zeros_at_dc(f) < needed) channel.fail("high_pass", why);
}

PerceptionParams read_perception(const YamlMap& m) {
  m.expect_only({"canal_long_time_constant_s", "canal_adaptation_time_constant_s", "otolith_gain",
                 "otolith_lead_time_constant_s", "otolith_long_time_constant_s",
                 "otolith_short_time_constant_s", "rotation_threshold_degps",
                 "specific_force_threshold_mps2"});
  PerceptionParams p;
  p.canal_long_time_constant_s =
      m.get_or("canal_long_time_constant_s", p.canal_long_time_constant_s);
  p.canal_adaptation_time_constant_s =
      m.get_or("canal_adaptation_time_constant_s", p.canal_adaptation_time_constant_s);
  p.otolith_gain = m.get_or("otolith_gain", p.otolith_gain);
  p.otolith_lead_time_constant_s =
      m.get_or("otolith_lead_time_constant_s", p.otolith_lead_time_constant_s);
  p.otolith_long_time_constant_s =
      m.get_or("otolith_long_time_constant_s", p.otolith_long_time_constant_s);
  p.otolith_short_time_constant_s =
      m.get_or("otolith_short_time_constant_s", p.otolith_short_time_constant_s);
  for (const char* key : {"canal_long_time_constant_s", "canal_adaptation_time_constant_s",
                          "otolith_gain", "otolith_lead_time_constant_s",
                          "otolith_long_time_constant_s", "otolith_short_time_constant_s"}) {
    if (m.has(key)) m.positive(key);
  }
  if (m.has("rotation_threshold_degps")) {
    const auto t = m.array<3>("rotation_threshold_degps");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(t[i] >= 0.0)) m.fail("rotation_threshold_degps", "thresholds must not be negative");
      p.rotation_threshold_radps[i] = t[i] * units::deg;
    }
  }
  if (m.has("specific_force_threshold_mps2")) {
    const auto t = m.array<3>("specific_force_threshold_mps2");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(t[i] >= 0.0)) {
        m.fail("specific_force_threshold_mps2", "thresholds must not be negative");
      }
      p.specific_force_threshold_mps2[i] = t[i];
    }
  }
  m.finish();
  return p;
}

}  // namespace

WashoutParams parse_washout(const YamlMap& root, double sample_rate_hz) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz >= 10.0 && sample_rate_hz <= 2000.0)) {
    root.fail("the washout runs at " + format_number(sample_rate_hz) +
              " Hz; supported rates are 10..2000 Hz");
  }
  // Unknown keys first, in every section: a misspelt section or channel name is then named
  // itself instead of surfacing as the section it should have been.
  root.expect_only({"design_sample_rate_hz", "gravity_mps2", "integrator", "translational", "tilt",
                    "rotational", "perception"});
  WashoutParams p;
  p.sample_rate_hz = sample_rate_hz;
  LoadContext ctx{sample_rate_hz, root.has("design_sample_rate_hz")};
  if (ctx.has_design_rate) {
    const double design = root.positive("design_sample_rate_hz");
    if (std::abs(design - sample_rate_hz) > 1e-9 * design) {
      root.fail("design_sample_rate_hz", "this set was designed for " + format_number(design) +
                                             " Hz but the washout runs at " +
                                             format_number(sample_rate_hz) + " Hz");
    }
  }
  p.gravity_mps2 = root.get_or("gravity_mps2", p.gravity_mps2);
  if (root.has("gravity_mps2")) root.in_range("gravity_mps2", 9.7, 9.9);
  const auto integrator_name = root.get_or<std::string>("integrator", "trapezoidal");
  if (integrator_name == "trapezoidal") {
    p.integrator = IntegratorKind::trapezoidal;
  } else if (integrator_name == "rectangular") {
    p.integrator = IntegratorKind::rectangular;
  } else {
    root.fail("integrator", "expected trapezoidal or rectangular, got '" + integrator_name + "'");
  }

  const YamlMap translational = root.map("translational");
  translational.expect_only({"x", "y", "z"});
  const std::array<const char*, 3> xyz = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const YamlMap ch = translational.map(xyz[i]);
    ch.expect_only({"scale", "limit_mps2", "high_pass"});
    p.translational[i] = read_gain(ch, "limit_mps2", 1.0);
    p.translational_high_pass[i] = read_filter(ch.map("high_pass"), FilterBand::high_pass, ctx);
    require_dc_zeros(ch, p.translational_high_pass[i], 2,
                     "the translational high-pass needs two zeros at DC (order 2 or more), or "
                     "the position after the double integrator drifts without bound");
    ch.finish();
  }
  translational.finish();

  const YamlMap tilt = root.map("tilt");
  tilt.expect_only({"rate_limit_degps", "angle_limit_deg", "x", "y"});
  p.tilt_rate_limit_radps = tilt.in_range("rate_limit_degps", 0.1, 30.0) * units::deg;
  p.tilt_angle_limit_rad = tilt.in_range("angle_limit_deg", 0.0, 30.0) * units::deg;
  for (std::size_t i = 0; i < 2; ++i) {
    const YamlMap ch = tilt.map(xyz[i]);
    ch.expect_only({"scale", "limit_mps2", "low_pass"});
    p.tilt[i] = read_gain(ch, "limit_mps2", 1.0);
    const YamlMap lp = ch.map("low_pass");
    p.tilt_low_pass[i] = read_filter(lp, FilterBand::low_pass, ctx);
    if (std::abs(dc_gain(p.tilt_low_pass[i]) - 1.0) > 1e-6) {
      ch.fail("low_pass", "the tilt low-pass must have unit DC gain (got " +
                              format_number(dc_gain(p.tilt_low_pass[i])) + ")");
    }
    ch.finish();
  }
  tilt.finish();

  const YamlMap rotational = root.map("rotational");
  rotational.expect_only({"roll", "pitch", "yaw"});
  const std::array<const char*, 3> rpy = {"roll", "pitch", "yaw"};
  for (std::size_t i = 0; i < 3; ++i) {
    const YamlMap ch = rotational.map(rpy[i]);
    ch.expect_only({"scale", "limit_degps", "high_pass"});
    p.rotational[i] = read_gain(ch, "limit_degps", units::deg);
    p.rotational_high_pass[i] = read_filter(ch.map("high_pass"), FilterBand::high_pass, ctx);
    require_dc_zeros(ch, p.rotational_high_pass[i], 1,
                     "the rotational high-pass needs a zero at DC, or the integrated angle "
                     "drifts without bound");
    ch.finish();
  }
  rotational.finish();

  if (const auto perception = root.optional_map("perception")) {
    p.perception = read_perception(*perception);
  }
  root.finish();
  return p;
}

WashoutParams load_washout(const std::filesystem::path& file, double sample_rate_hz) {
  return parse_washout(YamlMap::load_file(file), sample_rate_hz);
}

}  // namespace aw::cueing
