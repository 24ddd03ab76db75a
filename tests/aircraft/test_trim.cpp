#include <doctest/doctest.h>

#include <cmath>

#include "aircraft/airframe.hpp"
#include "aircraft/trim.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

Aircraft f16() {
  const aw::YamlMap root = aw::YamlMap::load_file(AW_SOURCE_DIR "/data/aircraft/f16.yaml");
  Aircraft a;
  a.params = read_aircraft_params(root);
  a.forces = read_force_model(root, a.params.mass.cg_ref_m);
  root.finish();
  return a;
}

struct PublishedTrim {
  double vt_fps, throttle, alpha_deg, elevator_deg;
};

// Stevens & Lewis, 3rd ed., Table 3.6-2: steady wings-level flight at sea level, xcg 0.35.
constexpr PublishedTrim table_3_6_2[] = {
    {130, 0.816, 45.6, 20.1},     {140, 0.736, 40.3, -1.36},   {150, 0.619, 34.6, 0.173},
    {170, 0.464, 27.2, 0.621},    {200, 0.287, 19.7, 0.723},   {260, 0.148, 11.6, -0.090},
    {300, 0.122, 8.49, -0.591},   {350, 0.107, 5.87, -0.539},  {400, 0.108, 4.16, -0.591},
    {440, 0.113, 3.19, -0.671},   {500, 0.137, 2.14, -0.756},  {540, 0.160, 1.63, -0.798},
    {600, 0.200, 1.04, -0.846},   {640, 0.230, 0.742, -0.871}, {700, 0.282, 0.382, -0.900},
    {800, 0.378, -0.045, -0.943},
};

}  // namespace

TEST_CASE("the F-16 reproduces the textbook's level-flight trims (Table 3.6-2)") {
  const Aircraft aircraft = f16();
  for (const PublishedTrim& p : table_3_6_2) {
    CAPTURE(p.vt_fps);
    TrimTarget target;
    target.airspeed_mps = p.vt_fps * units::ft;
    target.altitude_m = 0.0;
    const TrimResult r = trim(aircraft, target);
    REQUIRE_MESSAGE(r.converged, r.message);
    CHECK(std::abs(r.controls.throttle - p.throttle) <= 0.002);
    CHECK(std::abs(units::to_deg(r.alpha_rad) - p.alpha_deg) <= 0.05);
    CHECK(std::abs(units::to_deg(r.elevator_rad) - p.elevator_deg) <= 0.02);
    CHECK(std::abs(r.beta_rad) < 1e-9);
    CHECK(std::abs(r.cm_cg) < 1e-6);
  }
}
