// Pololu Maestro serial protocol (thesis 8.2.1; Pololu Maestro Servo Controller User's
// Guide, section 5.e "Serial Servo Commands"). Targets are in quarter-microseconds
// (6000 = 1500 us). Pure encoding: no I/O here.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace aw::comms::maestro {

// Set Multiple Targets (compact protocol, Mini Maestro 12/18/24):
//     0x9F, count, first channel, then per target: low 7 bits, high 7 bits.
// Six targets give the thesis's 15-byte frame. Throws std::invalid_argument for a target
// above 0x3FFF or a channel range beyond 127.
std::vector<std::uint8_t> set_multiple_targets(std::uint8_t first_channel,
                                               std::span<const std::uint16_t> targets);

}  // namespace aw::comms::maestro
