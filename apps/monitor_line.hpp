// The status line of `aeroworks monitor`, from the newest sample of each of the
// simulator's topics. Every value comes from another process on the network and is not
// trusted: text is printed as printable ASCII only (a peer's ESC, OSC, BEL, CR or LF would
// otherwise drive the terminal), numbers in fixed widths with "---" for a value that is
// not finite or does not fit, so the line stays one line of at most max_monitor_line_chars.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "aeroworks_topics.h"

namespace aw::apps {

// text with every byte outside printable ASCII (0x20..0x7e) replaced by '?', cut to
// max_chars.
std::string printable(std::string_view text, std::size_t max_chars);

// v with `precision` decimals, right-aligned in exactly `width` characters; "---",
// right-aligned, when v is not finite or needs more than `width` characters.
std::string fixed(double v, int width, int precision);

// SimStatus.fault_text is a string<80>: no more is shown.
inline constexpr std::size_t max_fault_chars = 80;
// The longest line monitor_line returns: every part present, OUT OF RANGE, a full fault
// text and NO SIMULATOR.
inline constexpr std::size_t max_monitor_line_chars = 258;

std::string monitor_line(const std::optional<AeroWorks_AircraftState>& aircraft,
                         const std::optional<AeroWorks_PlatformState>& platform,
                         const std::optional<AeroWorks_SimStatus>& status, bool simulator_alive);

}  // namespace aw::apps
