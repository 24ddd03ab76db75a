// The atmosphere at the aircraft: two selectable models.
//
// ISA: the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), seven layers of constant
// temperature gradient L_i in geopotential height H from -5 km to 84.852 km:
//   T = T_b + L (H - H_b)
//   p = p_b (T_b / T)^(g0 / (R L))          (L != 0)
//   p = p_b exp(-g0 (H - H_b) / (R T_b))     (L == 0)
//   rho = p / (R T), a = sqrt(gamma R T), mu = beta T^1.5 / (T + S)  (Sutherland)
// with R = 287.05287 J/(kg K), g0 = 9.80665 m/s^2, gamma = 1.4, beta = 1.458e-6,
// S = 110.4 K. Geopotential and geometric height: H = r0 Z / (r0 + Z), r0 = 6356766 m.
// An optional temperature offset dT shifts every layer's temperature (T = T_isa + dT)
// and the pressures follow from hydrostatic balance with sea-level pressure 101325 Pa,
// so dp/dH = -rho g0 still holds.
//
// Stevens & Lewis: the air-data model of "Aircraft Control and Simulation" (3rd ed.,
// the ADC routine): T = 519 (1 - 0.703e-5 h) degR, held at 390 degR from 35,000 ft;
// rho = 2.377e-3 (1 - 0.703e-5 h)^4.14 slug/ft^3; p = 1715 rho T; a = sqrt(1.4 1716.3 T);
// h in ft of geometric height. Used by textbook validation cases (the F-16).
// Units: SI in and out (m, K, Pa, kg/m^3, m/s, Pa s).
#pragma once

#include "aircraft/force_model.hpp"

namespace aw::aircraft {

enum class AtmosphereModel { isa1976, stevens_lewis };

struct AtmosphereParams {
  AtmosphereModel model = AtmosphereModel::isa1976;
  double temperature_offset_k = 0.0;  // ISA only
};

inline constexpr double isa_r0_m = 6356766.0;          // radius for geopotential height
inline constexpr double isa_gas_constant = 287.05287;  // J/(kg K), R*/M0

double geopotential_from_geometric_m(double geometric_m);
double geometric_from_geopotential_m(double geopotential_m);

// Sutherland's law, Pa s.
double sutherland_viscosity_pas(double temperature_k);

// ISA 1976 at a geopotential height; heights outside [-5 km, 84.852 km] are clamped to
// that range.
AirState isa1976(double geopotential_m, double temperature_offset_k = 0.0);
// The Stevens & Lewis model at a geometric height (clamped to [0, 70,000 ft], where its
// density formula stays positive and meaningful).
AirState stevens_lewis_air(double geometric_m);

// The selected model at a geometric height above mean sea level.
AirState air_state(const AtmosphereParams& params, double geometric_m);

}  // namespace aw::aircraft
