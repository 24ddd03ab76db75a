#include "comms/maestro.hpp"

#include <string>

namespace aw::comms::maestro {

std::vector<std::uint8_t> set_multiple_targets(std::uint8_t first_channel,
                                               std::span<const std::uint16_t> targets) {
  if (targets.empty() || targets.size() > 24 || first_channel + targets.size() > 128) {
    throw std::invalid_argument("Set Multiple Targets: channel range out of bounds");
  }
  std::vector<std::uint8_t> frame;
  frame.reserve(3 + 2 * targets.size());
  frame.push_back(0x9F);
  frame.push_back(static_cast<std::uint8_t>(targets.size()));
  frame.push_back(first_channel);
  for (const std::uint16_t t : targets) {
    if (t > 0x3FFF) {
      throw std::invalid_argument("Maestro target " + std::to_string(t) + " exceeds 14 bits");
    }
    frame.push_back(static_cast<std::uint8_t>(t & 0x7F));
    frame.push_back(static_cast<std::uint8_t>((t >> 7) & 0x7F));
  }
  return frame;
}

}  // namespace aw::comms::maestro
