#include <doctest/doctest.h>

#include "common/units.hpp"
#include "platform/feasibility.hpp"
#include "platform/workspace.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;
using aw::units::deg;

namespace {

const WorkspaceReport& full_size_report() {
  static const WorkspaceReport r = analyse_workspace(testing::full_size(), 11);
  return r;
}

}  // namespace

TEST_CASE("single-axis excursions end on the workspace boundary") {
  const Geometry& g = testing::model();
  for (std::size_t axis = 0; axis < 6; ++axis) {
    const AxisExcursion e = axis_excursion(g, axis);
    CHECK(e.negative < 0.0);
    CHECK(e.positive > 0.0);
    for (double end : {e.negative, e.positive}) {
      std::array<double, 6> o{};
      o[axis] = end;
      CHECK(is_feasible(g, offset_pose(g, o)));
      o[axis] = end * (1.0 + 1e-6);
      CHECK_FALSE(is_feasible(g, offset_pose(g, o)));
    }
  }
}

TEST_CASE("excursions respect the geometry's mirror symmetry: sway, roll and yaw are even") {
  const WorkspaceReport& r = full_size_report();
  for (std::size_t axis : {1U, 3U, 5U}) {
    CHECK(-r.single_axis[axis].negative ==
          doctest::Approx(r.single_axis[axis].positive).epsilon(1e-6));
  }
}

TEST_CASE("the full-size base reaches the excursions it was sized for") {
  // A commercial 6DOF base's budget: at least +/-0.23 m surge and sway, +/-0.18 m heave,
  // +/-20.5 deg roll and pitch, +/-22 deg yaw. It reaches more (the file's comment and the
  // README quote the report: yaw +/-25.1 deg, heave -0.20/+0.22 m).
  const WorkspaceReport& r = full_size_report();
  const double at_least[6] = {0.23, 0.23, 0.18, 20.5 * deg, 20.5 * deg, 22.0 * deg};
  for (std::size_t a = 0; a < 6; ++a) {
    INFO("axis ", kAxisNames[a]);
    CHECK(-r.single_axis[a].negative >= at_least[a]);
    CHECK(r.single_axis[a].positive >= at_least[a]);
  }
}

TEST_CASE("combined report and sweeps are consistent with their definitions") {
  const Geometry& g = testing::full_size();
  const WorkspaceReport& r = full_size_report();
  CHECK(r.combined_fraction > 0.0);
  CHECK(r.combined_fraction < 1.0);  // all axes at full excursion at once is out of reach
  std::array<double, 6> corner{};
  for (std::size_t a = 0; a < 6; ++a) corner[a] = r.combined_fraction * r.single_axis[a].positive;
  CHECK(is_feasible(g, offset_pose(g, corner)));
  for (const Sweep* s : {&r.translation, &r.rotation}) {
    CHECK(s->samples == 11 * 11 * 11);
    CHECK(s->feasible_samples > 0);
    CHECK(s->feasible_volume <= s->box_volume);
    // A 6x6 matrix's Frobenius condition number is at least 6.
    CHECK(s->min_condition_number >= 6.0);
    CHECK(s->max_condition_number <= g.max_condition_number);
  }
  // The translation sweep's box is the single-axis one; its feasible part holds the axes.
  CHECK(r.translation.box_volume ==
        doctest::Approx((r.single_axis[0].positive - r.single_axis[0].negative) *
                        (r.single_axis[1].positive - r.single_axis[1].negative) *
                        (r.single_axis[2].positive - r.single_axis[2].negative)));
}
