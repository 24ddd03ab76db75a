#include "common/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

namespace aw::units {
namespace {

struct Suffix {
  std::string_view text;
  double to_si;
};

// Longest suffixes first, so "ft/s" wins over "ft" and "deg/s" over "deg".
std::span<const Suffix> suffixes_for(Dimension dimension) {
  static constexpr std::array<Suffix, 2> length{{{"ft", ft}, {"m", 1.0}}};
  static constexpr std::array<Suffix, 5> speed{
      {{"ft/s", ft}, {"km/h", 1000.0 / 3600.0}, {"m/s", 1.0}, {"kts", kt}, {"kt", kt}}};
  static constexpr std::array<Suffix, 2> angle{{{"deg", deg}, {"rad", 1.0}}};
  static constexpr std::array<Suffix, 2> angular_rate{{{"deg/s", deg}, {"rad/s", 1.0}}};
  static constexpr std::array<Suffix, 3> time{{{"ms", 1e-3}, {"min", 60.0}, {"s", 1.0}}};
  switch (dimension) {
    case Dimension::length: return length;
    case Dimension::speed: return speed;
    case Dimension::angle: return angle;
    case Dimension::angular_rate: return angular_rate;
    case Dimension::time: return time;
    case Dimension::dimensionless: return {};
  }
  return {};
}

}  // namespace

std::string accepted_suffixes(Dimension dimension) {
  std::string out;
  for (const Suffix& s : suffixes_for(dimension)) {
    if (!out.empty()) out += ", ";
    out += s.text;
  }
  return out.empty() ? "none" : out;
}

double parse_quantity(std::string_view text, Dimension dimension) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc{} || end == first) {
    throw std::invalid_argument("'" + std::string(text) + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw std::invalid_argument("'" + std::string(text) + "' is not a finite number");
  }
  const std::string_view suffix(end, static_cast<std::size_t>(last - end));
  if (suffix.empty()) return value;
  for (const Suffix& s : suffixes_for(dimension)) {
    if (suffix == s.text) return value * s.to_si;
  }
  throw std::invalid_argument("'" + std::string(text) + "': unknown unit '" + std::string(suffix) +
                              "' (accepted: " + accepted_suffixes(dimension) + ")");
}

}  // namespace aw::units
