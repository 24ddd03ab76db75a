#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/csv_log.hpp"
#include "apps/plots.hpp"

using namespace aw::apps;

namespace {
std::filesystem::path temp_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("a log round-trips every value to ten significant digits") {
  const auto file = temp_dir("aw_csv") / "log.csv";
  {
    CsvLog log(file, {"t_s", "alt_m", "flag"});
    for (int i = 0; i < 1000; ++i) {
      const double t = i * 0.025;
      const double row[] = {t, 237.0 + std::sin(t) * 1e-3, i % 2 ? 1.0 : 0.0};
      log.row(row);
    }
    const double bad[] = {25.0, NAN, INFINITY};
    log.row(bad);
  }
  const CsvTable t = read_csv(file);
  REQUIRE(t.rows.size() == 1001);
  CHECK(t.columns == std::vector<std::string>{"t_s", "alt_m", "flag"});
  CHECK(t.rows[400][0] == doctest::Approx(10.0).epsilon(1e-12));
  CHECK(t.rows[400][1] == doctest::Approx(237.0 + std::sin(10.0) * 1e-3).epsilon(1e-10));
  CHECK(std::isnan(t.rows[1000][1]));
  CHECK(std::isnan(t.rows[1000][2]));  // infinities are faults too: written as nan
  CHECK_THROWS_WITH(t.index("speed"), "no column 'speed' in the log");
}

TEST_CASE("a row of the wrong width is refused, not written") {
  const auto file = temp_dir("aw_csv_width") / "log.csv";
  CsvLog log(file, {"a", "b"});
  const double row[] = {1.0};
  CHECK_THROWS(log.row(row));
  CHECK(log.rows() == 0);
}

TEST_CASE("gnuplot draws every panel of the thesis's plot set to PNG and SVG") {
  const auto dir = temp_dir("aw_plots");
  std::vector<std::string> columns{"t_s"};
  for (const PlotPanel& p : motion_panels())
    columns.insert(columns.end(), p.columns.begin(), p.columns.end());
  {
    CsvLog log(dir / "log.csv", columns);
    std::vector<double> row(columns.size());
    for (int i = 0; i < 200; ++i) {
      for (std::size_t c = 0; c < row.size(); ++c)
        row[c] = std::sin(0.05 * i + static_cast<double>(c));
      row[0] = 0.025 * i;
      log.row(row);
    }
  }
  CHECK(motion_panels().size() == 8);
  std::string error;
  REQUIRE_MESSAGE(draw_plots(dir / "log.csv", dir, "motion", motion_panels(), error), error);
  CHECK(std::filesystem::file_size(dir / "motion.png") > 10000);
  std::ifstream svg(dir / "motion.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  CHECK(text.find("<svg") != std::string::npos);
  CHECK(text.find("Leg lengths") != std::string::npos);
}
