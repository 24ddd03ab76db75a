#include "aircraft/controls.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace aw::aircraft {

namespace {

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

double scale_unit_command(const SurfaceParams& s, double u) {
  u = std::clamp(finite_or_zero(u), -1.0, 1.0);
  return u >= 0.0 ? u * s.max_rad : -u * s.min_rad;
}

SurfaceParams read_surface(const YamlMap& m, bool flaps) {
  SurfaceParams s;
  s.max_rad = m.in_range("max_deg", 0.0, 90.0) * units::deg;
  const double min_deg = m.get_or<double>("min_deg", flaps ? 0.0 : -units::to_deg(s.max_rad));
  if (!(min_deg <= 0.0 && min_deg >= -90.0)) m.fail("min_deg", "must lie in [-90, 0]");
  s.min_rad = min_deg * units::deg;
  s.time_constant_s = m.in_range("time_constant_s", 0.0, 10.0);
  m.finish();
  return s;
}

}  // namespace

double limit_deflection(const SurfaceParams& s, double rad) {
  return std::clamp(finite_or_zero(rad), s.min_rad, s.max_rad);
}

SurfaceDeflections commanded_deflections(const ControlsParams& p, const ControlInputs& u) {
  SurfaceDeflections d;
  const SurfaceParams& el = p[Surface::elevator];
  const double trim = std::clamp(finite_or_zero(u.pitch_trim), -1.0, 1.0) * p.pitch_trim_max_rad;
  d[Surface::elevator] = limit_deflection(el, scale_unit_command(el, u.elevator) + trim);
  d[Surface::aileron] = scale_unit_command(p[Surface::aileron], u.aileron);
  d[Surface::rudder] = scale_unit_command(p[Surface::rudder], u.rudder);
  d[Surface::flaps] = limit_deflection(p[Surface::flaps], u.flaps_deg * units::deg);
  return d;
}

ControlsParams read_controls_params(const YamlMap& controls) {
  ControlsParams p;
  p.surfaces[static_cast<std::size_t>(Surface::elevator)] =
      read_surface(controls.map("elevator"), false);
  p.surfaces[static_cast<std::size_t>(Surface::aileron)] =
      read_surface(controls.map("aileron"), false);
  p.surfaces[static_cast<std::size_t>(Surface::rudder)] =
      read_surface(controls.map("rudder"), false);
  if (const auto flaps = controls.optional_map("flaps")) {
    p.surfaces[static_cast<std::size_t>(Surface::flaps)] = read_surface(*flaps, true);
  }
  if (const auto trim = controls.optional_map("pitch_trim")) {
    p.pitch_trim_max_rad = trim->in_range("max_deg", 0.0, 90.0) * units::deg;
    trim->finish();
  }
  controls.finish();
  return p;
}

}  // namespace aw::aircraft
