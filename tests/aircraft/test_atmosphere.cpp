#include <doctest/doctest.h>

#include "aircraft/atmosphere.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;

TEST_CASE("ISA 1976 at 0, 5000, 11000 and 20000 m geopotential matches the published table") {
  // NOAA-S/T 76-1562 table I (geopotential heights), within 0.01 %.
  struct Row {
    double h_m, t_k, p_pa, rho;
  };
  const Row rows[] = {{0.0, 288.15, 101325.0, 1.225},
                      {5000.0, 255.65, 54019.9, 0.736115},
                      {11000.0, 216.65, 22632.1, 0.363918},
                      {20000.0, 216.65, 5474.89, 0.0880349}};
  for (const Row& row : rows) {
    CAPTURE(row.h_m);
    const AirState air = isa1976(row.h_m);
    CHECK(air.temperature_k == doctest::Approx(row.t_k).epsilon(1e-4));
    CHECK(air.pressure_pa == doctest::Approx(row.p_pa).epsilon(1e-4));
    CHECK(air.density_kgpm3 == doctest::Approx(row.rho).epsilon(1e-4).scale(0));
  }
  // Sea level: a = 340.294 m/s, mu = 1.7894e-5 Pa s.
  CHECK(isa1976(0.0).speed_of_sound_mps == doctest::Approx(340.294).epsilon(1e-5));
  CHECK(isa1976(0.0).dynamic_viscosity_pas == doctest::Approx(1.7894e-5).epsilon(1e-4).scale(0));
  // 32 km geopotential: T 228.65 K, p 868.019 Pa (top of the third layer).
  CHECK(isa1976(32000.0).temperature_k == doctest::Approx(228.65).epsilon(1e-6));
  CHECK(isa1976(32000.0).pressure_pa == doctest::Approx(868.019).epsilon(1e-4));
}

TEST_CASE("geometric and geopotential heights convert both ways") {
  // The tropopause at 11 km geopotential is 11019 m geometric (NOAA table I).
  CHECK(geometric_from_geopotential_m(11000.0) == doctest::Approx(11019.07).epsilon(1e-6));
  for (double z : {-3000.0, 0.0, 1234.5, 20000.0, 80000.0}) {
    CHECK(geometric_from_geopotential_m(geopotential_from_geometric_m(z)) ==
          doctest::Approx(z).epsilon(1e-12));
  }
  // Through air_state, which takes geometric height: 20 km geometric is 19937 m
  // geopotential, where p = 5529.3 Pa and rho = 0.088910 kg/m^3 (NOAA table I, geometric).
  const AirState air = air_state({}, 20000.0);
  CHECK(air.pressure_pa == doctest::Approx(5529.3).epsilon(1e-4));
  CHECK(air.density_kgpm3 == doctest::Approx(0.088910).epsilon(1e-4).scale(0));
}

TEST_CASE("a temperature offset keeps sea-level pressure and hydrostatic balance") {
  const double dt = 15.0;
  const AirState sl = isa1976(0.0, dt);
  CHECK(sl.pressure_pa == doctest::Approx(101325.0).epsilon(1e-12));
  CHECK(sl.temperature_k == doctest::Approx(303.15).epsilon(1e-12));
  CHECK(sl.density_kgpm3 == doctest::Approx(101325.0 / (287.05287 * 303.15)).epsilon(1e-12));
  // dp/dH = -rho g0 at heights inside gradient and isothermal layers.
  for (double h : {1000.0, 8000.0, 15000.0, 25000.0, 40000.0, 60000.0}) {
    CAPTURE(h);
    const double step = 1.0;
    const double dpdh =
        (isa1976(h + step, dt).pressure_pa - isa1976(h - step, dt).pressure_pa) / (2 * step);
    CHECK(dpdh ==
          doctest::Approx(-isa1976(h, dt).density_kgpm3 * aw::units::g0).epsilon(1e-6).scale(0));
  }
  // Warmer air is thinner at the same pressure height.
  CHECK(isa1976(3000.0, dt).density_kgpm3 < isa1976(3000.0).density_kgpm3);
}

TEST_CASE("out-of-range heights give finite, clamped air") {
  const AirState high = isa1976(1e6);
  CHECK(high.pressure_pa == doctest::Approx(isa1976(84852.0).pressure_pa));
  CHECK(isa1976(-1e5).temperature_k == doctest::Approx(320.65));  // -5 km: 288.15 + 32.5
  CHECK(stevens_lewis_air(-100.0).density_kgpm3 ==
        doctest::Approx(stevens_lewis_air(0.0).density_kgpm3));
}

TEST_CASE("Stevens & Lewis air data: textbook constants and closeness to ISA") {
  using aw::units::ft;
  const AirState sl = stevens_lewis_air(0.0);
  // 2.377e-3 slug/ft^3 = 1.22505 kg/m^3; 519 degR = 288.33 K.
  CHECK(sl.density_kgpm3 == doctest::Approx(1.22505).epsilon(1e-5));
  CHECK(sl.temperature_k == doctest::Approx(288.333).epsilon(1e-5));
  // From 35,000 ft the temperature is held at 390 degR = 216.67 K.
  CHECK(stevens_lewis_air(40000.0 * ft).temperature_k == doctest::Approx(216.667).epsilon(1e-5));
  // It is a fit of the standard atmosphere: density within 1 % of ISA up to 30,000 ft.
  AtmosphereParams sl_model;
  sl_model.model = AtmosphereModel::stevens_lewis;
  for (double h_ft : {5000.0, 10000.0, 20000.0, 30000.0}) {
    CAPTURE(h_ft);
    CHECK(air_state(sl_model, h_ft * ft).density_kgpm3 ==
          doctest::Approx(air_state({}, h_ft * ft).density_kgpm3).epsilon(0.01).scale(0));
  }
}
