// What the tests of `aeroworks run` share: a fresh output folder per test, the run's
// summary.json, and the values of a log column over a time window.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/csv_log.hpp"

namespace aw::apps::testing {

// An empty folder under the build tree for one test's run.
inline std::filesystem::path out_dir(const std::string& name) {
  const auto dir = std::filesystem::path(AW_BINARY_DIR) / "test-runs" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline nlohmann::json summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

// Values of a column over the time window [t0, t1]; at least three, or the test stops.
inline std::vector<double> window(const CsvTable& log, const std::string& column, double t0,
                                  double t1) {
  const std::size_t ti = log.index("t_s"), ci = log.index(column);
  std::vector<double> out;
  for (const auto& r : log.rows) {
    if (r[ti] >= t0 && r[ti] <= t1) out.push_back(r[ci]);
  }
  REQUIRE_MESSAGE(out.size() > 2, column, " has no rows between ", t0, " and ", t1, " s");
  return out;
}

inline double max_of(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}
inline double min_of(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

}  // namespace aw::apps::testing
