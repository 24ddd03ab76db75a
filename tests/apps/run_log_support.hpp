// What the tests of `aeroworks run` share: a fresh output folder per test, edited copies of
// the shipped scenarios, the run's summary.json, and the values of a log column over a
// time window.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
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

// A copy of the shipped data/scenarios/<name> at `file`, its text changed by `edit`; its
// relative paths (../aircraft/...) are made absolute, so they point back into data/.
inline std::filesystem::path scenario_copy(const std::string& name,
                                           const std::filesystem::path& file,
                                           const std::function<void(std::string&)>& edit) {
  const std::filesystem::path data = std::filesystem::path(AW_SOURCE_DIR) / "data";
  std::ifstream in(data / "scenarios" / name);
  REQUIRE_MESSAGE(in.good(), "no shipped scenario ", name);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  edit(text);
  for (std::size_t at; (at = text.find("../")) != std::string::npos;) {
    text.replace(at, 3, data.string() + "/");
  }
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

// Replaces the first `from` in text by `to`; the test stops if there is none.
inline void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "no '", from, "' to replace");
  text.replace(at, from.size(), to);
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
