// Units at the edges. Inside the code everything is SI (m, kg, s, rad); degrees, knots and
// feet exist only where a human reads or types a number (DESIGN.md, "Conventions").
//
// parse_quantity reads a command-line number that may carry a unit suffix ("3deg",
// "502ft/s", "120kt") and returns it in SI for the dimension the caller expects.
#pragma once

#include <numbers>
#include <string>
#include <string_view>

namespace aw::units {

inline constexpr double deg = std::numbers::pi / 180.0;  // rad per degree
inline constexpr double ft = 0.3048;                     // m per foot (exact)
inline constexpr double inch = 0.0254;                   // m per inch (exact)
inline constexpr double kt = 1852.0 / 3600.0;            // m/s per knot (exact)
inline constexpr double lbf = 4.4482216152605;           // N per pound-force (exact)
inline constexpr double lbm = 0.45359237;                // kg per pound-mass (exact)
inline constexpr double slug = lbf / ft;                 // kg per slug
inline constexpr double g0 = 9.80665;                    // m/s^2, standard gravity (exact)

constexpr double to_deg(double rad) {
  return rad / deg;
}
constexpr double from_deg(double degrees) {
  return degrees * deg;
}

enum class Dimension { length, speed, angle, angular_rate, time, dimensionless };

// Parses "<number>[suffix]" for the given dimension; a bare number is SI. Throws
// std::invalid_argument with a message that names the text and the accepted suffixes.
double parse_quantity(std::string_view text, Dimension dimension);

// The suffixes parse_quantity accepts for a dimension, for help texts ("m, ft").
std::string accepted_suffixes(Dimension dimension);

}  // namespace aw::units
