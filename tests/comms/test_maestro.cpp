#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "comms/maestro.hpp"

TEST_CASE("six targets give the thesis's 15-byte Set Multiple Targets frame") {
  // Thesis 8.2.1: 0x9F, 6, channel 0, then target & 0x7F, (target >> 7) & 0x7F each.
  // 6000 = 0b101110 1110000 -> 0x70, 0x2E (Maestro guide's own example for 1500 us).
  const std::array<std::uint16_t, 6> targets{6000, 4000, 8000, 1, 0x3FFF, 7040};
  const std::vector<std::uint8_t> expected{0x9F, 0x06, 0x00, 0x70, 0x2E, 0x20, 0x1F, 0x40,
                                           0x3E, 0x01, 0x00, 0x7F, 0x7F, 0x00, 0x37};
  CHECK(aw::comms::maestro::set_multiple_targets(0, targets) == expected);
}

TEST_CASE("a target beyond 14 bits is refused, never truncated") {
  const std::array<std::uint16_t, 1> too_big{0x4000};
  CHECK_THROWS(aw::comms::maestro::set_multiple_targets(0, too_big));
}
