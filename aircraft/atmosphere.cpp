#include "aircraft/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/units.hpp"

namespace aw::aircraft {

namespace {

constexpr double gamma_air = 1.4;
constexpr double sea_level_pressure_pa = 101325.0;

struct Layer {
  double base_m;         // geopotential height of the layer's base
  double lapse_k_per_m;  // dT/dH
};

// NOAA-S/T 76-1562 table 4.
constexpr std::array<Layer, 7> layers{{{0.0, -6.5e-3},
                                       {11000.0, 0.0},
                                       {20000.0, 1.0e-3},
                                       {32000.0, 2.8e-3},
                                       {47000.0, 0.0},
                                       {51000.0, -2.8e-3},
                                       {71000.0, -2.0e-3}}};
constexpr double bottom_m = -5000.0;
constexpr double top_m = 84852.0;

// Pressure ratio across part of one layer, from base temperature t_base.
double pressure_ratio(const Layer& layer, double t_base, double dh) {
  const double k = units::g0 / isa_gas_constant;
  if (layer.lapse_k_per_m == 0.0) return std::exp(-k * dh / t_base);
  return std::pow(t_base / (t_base + layer.lapse_k_per_m * dh), k / layer.lapse_k_per_m);
}

AirState from_temperature_pressure(double t, double p) {
  AirState air;
  air.temperature_k = t;
  air.pressure_pa = p;
  air.density_kgpm3 = p / (isa_gas_constant * t);
  air.speed_of_sound_mps = std::sqrt(gamma_air * isa_gas_constant * t);
  air.dynamic_viscosity_pas = sutherland_viscosity_pas(t);
  return air;
}

}  // namespace

double geopotential_from_geometric_m(double geometric_m) {
  return isa_r0_m * geometric_m / (isa_r0_m + geometric_m);
}

double geometric_from_geopotential_m(double geopotential_m) {
  return isa_r0_m * geopotential_m / (isa_r0_m - geopotential_m);
}

double sutherland_viscosity_pas(double temperature_k) {
  return 1.458e-6 * temperature_k * std::sqrt(temperature_k) / (temperature_k + 110.4);
}

AirState isa1976(double geopotential_m, double temperature_offset_k) {
  const double h = std::clamp(geopotential_m, bottom_m, top_m);
  // Walk up from sea level (or down, below it) accumulating the pressure ratio of each
  // layer crossed; eight layers at most, cheap enough to do at every call.
  double t_base = 288.15 + temperature_offset_k;
  double p = sea_level_pressure_pa;
  if (h < 0.0) {
    const double t = t_base + layers[0].lapse_k_per_m * h;
    return from_temperature_pressure(t, p * pressure_ratio(layers[0], t_base, h));
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Layer& layer = layers[i];
    const double top = i + 1 < layers.size() ? layers[i + 1].base_m : top_m;
    if (h <= top) {
      const double dh = h - layer.base_m;
      return from_temperature_pressure(t_base + layer.lapse_k_per_m * dh,
                                       p * pressure_ratio(layer, t_base, dh));
    }
    const double dh = top - layer.base_m;
    p *= pressure_ratio(layer, t_base, dh);
    t_base += layer.lapse_k_per_m * dh;
  }
  return from_temperature_pressure(t_base, p);  // not reached: h <= top_m
}

AirState stevens_lewis_air(double geometric_m) {
  const double h_ft = std::clamp(geometric_m / units::ft, 0.0, 70000.0);
  const double tfac = 1.0 - 0.703e-5 * h_ft;
  const double t_rankine = h_ft >= 35000.0 ? 390.0 : 519.0 * tfac;
  const double rho_slugft3 = 2.377e-3 * std::pow(tfac, 4.14);
  const double p_psf = 1715.0 * rho_slugft3 * t_rankine;
  constexpr double slug_per_ft3 = units::slug / (units::ft * units::ft * units::ft);
  constexpr double psf = units::lbf / (units::ft * units::ft);

  AirState air;
  air.temperature_k = t_rankine * 5.0 / 9.0;
  air.density_kgpm3 = rho_slugft3 * slug_per_ft3;
  air.pressure_pa = p_psf * psf;
  air.speed_of_sound_mps = std::sqrt(1.4 * 1716.3 * t_rankine) * units::ft;
  air.dynamic_viscosity_pas = sutherland_viscosity_pas(air.temperature_k);
  return air;
}

AirState air_state(const AtmosphereParams& params, double geometric_m) {
  switch (params.model) {
    case AtmosphereModel::stevens_lewis: return stevens_lewis_air(geometric_m);
    case AtmosphereModel::isa1976: break;
  }
  return isa1976(geopotential_from_geometric_m(geometric_m), params.temperature_offset_k);
}

}  // namespace aw::aircraft
