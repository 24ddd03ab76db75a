// The columns of a run's log.csv: one row a frame, every column named with its unit.
// Names and values are defined side by side (run_log.cpp) so they cannot drift apart.
#pragma once

#include <string>
#include <vector>

#include "apps/simulator.hpp"

namespace aw::apps {

const std::vector<std::string>& run_log_columns();
// Fills row (resized to the column count) from one frame.
void run_log_row(const FrameOutput& frame, std::vector<double>& row);

}  // namespace aw::apps
