// aeroworks ik: the thesis's inverse kinematics demonstration (3.3.1) as a tool.
//   aeroworks ik --platform FILE --pose X Y Z ROLL PITCH YAW [--format table|json]
//                [--draw FILE.svg]
//   aeroworks ik --platform FILE --workspace [--format table|json] [--grid N]
// The translation is from the neutral pose, the rotation about the upper platform centre;
// numbers are metres and radians unless suffixed ("5deg", "2ft").
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "common/units.hpp"
#include "platform/feasibility.hpp"
#include "platform/geometry.hpp"
#include "platform/head_frame.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/servo_pulse.hpp"
#include "platform/workspace.hpp"

namespace aw::apps {
namespace {

namespace pf = aw::platform;

struct IkOptions {
  std::string platform_file;
  std::vector<std::string> pose_text;
  std::string format = "table";
  std::string draw_file;
  bool workspace = false;
  int grid = 21;
};

using Json = nlohmann::ordered_json;  // keys in the order a reader expects them

// A number that is not finite (an unreachable leg has no length) is null in JSON.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json json_joints(const pf::Joints& joints) {
  Json items = Json::array();
  for (const Eigen::Vector3d& j : joints)
    items.push_back({number(j.x()), number(j.y()), number(j.z())});
  return items;
}

// The pose as the user wrote it: offsets from neutral.
struct Offsets {
  Eigen::Vector3d d_m;
  double roll_rad, pitch_rad, yaw_rad;
};

Offsets offsets_of(const pf::Geometry& g, const pf::Pose& p) {
  return {pf::displacement_from_neutral(g, p), p.roll_rad, p.pitch_rad, p.yaw_rad};
}

Json json_offsets(const Offsets& o) {
  return {{"x_m", number(o.d_m.x())},
          {"y_m", number(o.d_m.y())},
          {"z_m", number(o.d_m.z())},
          {"roll_deg", number(units::to_deg(o.roll_rad))},
          {"pitch_deg", number(units::to_deg(o.pitch_rad))},
          {"yaw_deg", number(units::to_deg(o.yaw_rad))}};
}

std::string text_offsets(const Offsets& o) {
  return fmt::format(
      "x {:+.4f} m  y {:+.4f} m  z {:+.4f} m  roll {:+.3f} deg  pitch {:+.3f} deg  "
      "yaw {:+.3f} deg",
      o.d_m.x(), o.d_m.y(), o.d_m.z(), units::to_deg(o.roll_rad), units::to_deg(o.pitch_rad),
      units::to_deg(o.yaw_rad));
}

const char* yes_no(bool b) {
  return b ? "yes" : "no";
}

// --- SVG: top view (x up the page, y to the right) and side view (x to the right, up) ---

void draw_svg(const std::string& file, const pf::Geometry& g, const pf::Pose& pose,
              const pf::InverseKinematics& ik) {
  double extent = 0.0;
  for (std::size_t i = 0; i < pf::kLegs; ++i) {
    extent = std::max({extent, g.base_w_m[i].head<2>().norm(), ik.platform_w_m[i].norm()});
  }
  extent = std::max(extent, g.neutral_height_m) * 1.25;
  const double size = 400.0, scale = size / (2.0 * extent);
  std::string body;
  // Panel origin (pixels) and a projection of W onto the page.
  auto line = [&](double x1, double y1, double x2, double y2, const char* colour, double w) {
    body += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
        "stroke-width=\"{}\"/>\n",
        x1, y1, x2, y2, colour, w);
  };
  for (int view = 0; view < 2; ++view) {
    const double ox = view == 0 ? size / 2 : 1.5 * size + 20;
    const double oy = view == 0 ? size / 2 : size * 0.9;
    auto page = [&](const Eigen::Vector3d& w) -> std::pair<double, double> {
      if (view == 0) return {ox + scale * w.y(), oy - scale * w.x()};
      return {ox + scale * w.x(), oy + scale * w.z()};
    };
    auto segment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* colour,
                       double w) {
      const auto [x1, y1] = page(a);
      const auto [x2, y2] = page(b);
      line(x1, y1, x2, y2, colour, w);
    };
    body += fmt::format(
        "<text x=\"{}\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">{}</text>\n",
        ox - size / 2 + 10, view == 0 ? "top view (x up, y right)" : "side view (x right, z up)");
    for (std::size_t i = 0; i < pf::kLegs; ++i) {
      const std::size_t k = (i + 1) % pf::kLegs;
      segment(g.base_w_m[i], g.base_w_m[k], "#555555", 2);
      segment(ik.platform_w_m[i], ik.platform_w_m[k], "#1f5fbf", 2);
      if (g.type == pf::ActuatorType::rotary_servo) {
        segment(g.base_w_m[i], ik.rod_base_w_m[i], "#d08000", 3);
        segment(ik.rod_base_w_m[i], ik.platform_w_m[i], "#c03030", 1.5);
      } else {
        segment(g.base_w_m[i], ik.platform_w_m[i], "#c03030", 3);
      }
    }
    const auto [hx, hy] = page(pf::head_position_w_m(g, pose));
    body += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"#208020\"/>\n", hx, hy);
  }
  const std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{2}"
      "</svg>\n",
      2 * size + 20, size, body);
  // stdio rather than a stream: each failing call sets errno, so the error can say why.
  std::FILE* out = std::fopen(file.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + file + ": " + std::strerror(errno));
  const bool written = std::fwrite(svg.data(), 1, svg.size(), out) == svg.size();
  const int write_errno = errno;
  if (std::fclose(out) != 0 || !written) {
    throw std::runtime_error("cannot write " + file + ": " +
                             std::strerror(written ? errno : write_errno));
  }
}

// --- the pose report ---

int run_pose(const IkOptions& o, const pf::Geometry& g) {
  if (o.pose_text.size() != 6) throw CLI::ValidationError("--pose", "needs six numbers");
  std::array<double, 6> v{};
  for (std::size_t k = 0; k < 6; ++k) {
    const auto dim = k < 3 ? units::Dimension::length : units::Dimension::angle;
    try {
      v[k] = units::parse_quantity(o.pose_text[k], dim);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--pose", e.what());
    }
  }
  const pf::Pose pose = pf::offset_pose(g, v);
  const pf::Feasibility f = pf::assess(g, pose);
  const pf::PullBack limited = pf::pull_back(g, pf::neutral_pose(g), pose);
  const pf::InverseKinematics& limited_ik = limited.ik;
  const bool rotary = g.type == pf::ActuatorType::rotary_servo;
  std::vector<int> targets;
  if (rotary) {
    for (std::uint16_t t : pf::maestro_targets(g, limited_ik.servo_angles_rad))
      targets.push_back(t);
  }
  // Without a conditioned solution det J and kappa are not defined.
  const double det = f.reachable ? f.conditioning.determinant : std::nan("");
  const double kappa = f.reachable ? f.conditioning.condition_number : std::nan("");

  if (!o.draw_file.empty()) draw_svg(o.draw_file, g, limited.pose, limited_ik);

  if (o.format == "json") {
    Json legs = Json::array(), servos = Json::array();
    Json commanded_legs = Json::array(), commanded_servos = Json::array();
    for (double l : f.ik.leg_lengths_m) legs.push_back(number(l));
    for (double l : limited_ik.leg_lengths_m) commanded_legs.push_back(number(l));
    if (rotary) {
      for (double a : f.ik.servo_angles_rad) servos.push_back(number(units::to_deg(a)));
      for (double a : limited_ik.servo_angles_rad)
        commanded_servos.push_back(number(units::to_deg(a)));
    }
    const Json j = {{"platform", g.name},
                    {"actuator_type", rotary ? "rotary_servo" : "linear"},
                    {"neutral_height_m", number(g.neutral_height_m)},
                    {"pose", json_offsets(offsets_of(g, pose))},
                    {"leg_lengths_m", legs},
                    {"servo_angles_deg", servos},
                    {"maestro_targets", targets},
                    {"jacobian_det", number(det)},
                    {"condition_number", number(kappa)},
                    {"feasible", f.feasible()},
                    {"within_limits", f.within_limits},
                    {"reachable", f.reachable},
                    {"well_conditioned", f.well_conditioned},
                    {"limited", limited.limited},
                    {"limited_pose", json_offsets(offsets_of(g, limited.pose))},
                    {"commanded_leg_lengths_m", commanded_legs},
                    {"commanded_servo_angles_deg", commanded_servos},
                    {"base_joints_m", json_joints(g.base_w_m)},
                    {"platform_joints_m", f.finite ? json_joints(f.ik.platform_w_m) : Json()}};
    fmt::print("{}\n", j.dump(2));
    return 0;
  }

  fmt::print("platform: {} ({})\n", g.name, o.platform_file);
  fmt::print("neutral height: {:.4f} m\n", g.neutral_height_m);
  fmt::print("requested pose from neutral: {}\n", text_offsets(offsets_of(g, pose)));
  fmt::print("feasible: {} (within limits: {}, reachable: {}, well conditioned: {})\n",
             yes_no(f.feasible()), yes_no(f.within_limits), yes_no(f.reachable),
             yes_no(f.well_conditioned));
  fmt::print("det J: {:.6g} m^3   condition number: {:.4g} (limit {:.4g})\n", det, kappa,
             g.max_condition_number);
  // The requested pose's legs and servo angles; then the commanded pose (the request
  // pulled back when it is not feasible) with what would be sent for it, in a table of its
  // own so that no row mixes the two.
  fmt::print("\n{:>3} {:>10}", "leg", "length_m");
  if (rotary) fmt::print(" {:>10}", "servo_deg");
  fmt::print("\n");
  for (std::size_t i = 0; i < pf::kLegs; ++i) {
    fmt::print("{:>3} {:>10.5f}", i, f.ik.leg_lengths_m[i]);
    if (rotary) fmt::print(" {:>10.3f}", units::to_deg(f.ik.servo_angles_rad[i]));
    fmt::print("\n");
  }
  fmt::print("\ncommanded pose{}: {}\n",
             limited.limited ? " (pulled back: OUT OF RANGE)" : " (the requested one)",
             text_offsets(offsets_of(g, limited.pose)));
  if (!rotary && !limited.limited) return 0;
  fmt::print("\n{:>3} {:>10}", "leg", "length_m");
  if (rotary) fmt::print(" {:>10} {:>7} {:>8} {:>8}", "servo_deg", "channel", "pulse_us", "target");
  fmt::print("\n");
  for (std::size_t i = 0; i < pf::kLegs; ++i) {
    fmt::print("{:>3} {:>10.5f}", i, limited_ik.leg_lengths_m[i]);
    if (rotary) {
      fmt::print(" {:>10.3f} {:>7} {:>8.1f} {:>8}", units::to_deg(limited_ik.servo_angles_rad[i]),
                 g.servos.channels[i].channel, targets[i] / 4.0, targets[i]);
    }
    fmt::print("\n");
  }
  if (rotary) fmt::print("Maestro targets in quarter-microseconds.\n");
  return 0;
}

// --- the workspace report ---

int run_workspace(const IkOptions& o, const pf::Geometry& g) {
  const pf::WorkspaceReport r = pf::analyse_workspace(g, o.grid);
  auto shown = [](std::size_t axis, double v) { return axis < 3 ? v : units::to_deg(v); };
  if (o.format == "json") {
    Json axes = Json::object();
    for (std::size_t a = 0; a < 6; ++a) {
      const std::string unit = a < 3 ? "m" : "deg";
      axes[pf::kAxisNames[a]] = {{"negative_" + unit, number(shown(a, r.single_axis[a].negative))},
                                 {"positive_" + unit, number(shown(a, r.single_axis[a].positive))}};
    }
    auto sweep = [](const pf::Sweep& s, const std::string& unit) {
      return Json{{"samples", s.samples},
                  {"feasible_samples", s.feasible_samples},
                  {"box_volume_" + unit, number(s.box_volume)},
                  {"feasible_volume_" + unit, number(s.feasible_volume)},
                  {"min_condition_number", number(s.min_condition_number)},
                  {"max_condition_number", number(s.max_condition_number)}};
    };
    const Json j = {{"platform", g.name},
                    {"neutral_height_m", number(g.neutral_height_m)},
                    {"neutral_condition_number", number(r.neutral_condition_number)},
                    {"single_axis", axes},
                    {"combined_fraction", number(r.combined_fraction)},
                    {"translation_sweep", sweep(r.translation, "m3")},
                    {"rotation_sweep", sweep(r.rotation, "rad3")}};
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  fmt::print("platform: {} ({})\n", g.name, o.platform_file);
  fmt::print("neutral height {:.4f} m, condition number at neutral {:.4g} (limit {:.4g})\n\n",
             g.neutral_height_m, r.neutral_condition_number, g.max_condition_number);
  fmt::print("single-axis excursions from neutral (others held at neutral)\n");
  fmt::print("{:>6} {:>10} {:>10} {:>5}\n", "axis", "negative", "positive", "unit");
  for (std::size_t a = 0; a < 6; ++a) {
    fmt::print("{:>6} {:>10.4f} {:>10.4f} {:>5}\n", pf::kAxisNames[a],
               shown(a, r.single_axis[a].negative), shown(a, r.single_axis[a].positive),
               a < 3 ? "m" : "deg");
  }
  fmt::print(
      "\ncombined: all six axes at once reach {:.1f}% of their single-axis excursions "
      "(worst of 64 sign combinations)\n",
      100.0 * r.combined_fraction);
  auto sweep = [](const char* what, const pf::Sweep& s, const char* unit) {
    fmt::print(
        "{} sweep: {}/{} grid samples feasible, feasible volume {:.4g} {} of a {:.4g} {} "
        "box, condition number {:.4g}..{:.4g}\n",
        what, s.feasible_samples, s.samples, s.feasible_volume, unit, s.box_volume, unit,
        s.min_condition_number, s.max_condition_number);
  };
  sweep("translation (no rotation)", r.translation, "m^3");
  sweep("rotation (centre at neutral)", r.rotation, "rad^3");
  return 0;
}

}  // namespace

void register_ik_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<IkOptions>();
  CLI::App* ik = app.add_subcommand(
      "ik",
      "Inverse kinematics of a motion platform: leg lengths, servo angles, Maestro targets, "
      "Jacobian and feasibility for one pose, or the workspace report (thesis 3.3.1)");
  ik->add_option("--platform", options->platform_file, "platform geometry YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  auto* pose = ik->add_option("--pose", options->pose_text,
                              "X Y Z ROLL PITCH YAW from the neutral pose (m and rad unless "
                              "suffixed: 0.1m, 2ft, 5deg)")
                   ->expected(6);
  auto* workspace = ik->add_flag("--workspace", options->workspace, "print the workspace report");
  pose->excludes(workspace);
  ik->add_option("--format", options->format, "output format")
      ->check(CLI::IsMember({"table", "json"}));
  ik->add_option("--draw", options->draw_file, "write an SVG drawing (top and side view)")
      ->check(non_empty_name("a file name"))
      ->needs(pose);
  ik->add_option("--grid", options->grid, "grid points per axis of the workspace sweeps")
      ->check(CLI::Range(2, 200))
      ->needs(workspace);
  ik->callback([options, &exit_code, pose, workspace] {
    if (pose->count() == 0 && workspace->count() == 0) {
      throw CLI::ValidationError("ik", "give --pose X Y Z ROLL PITCH YAW or --workspace");
    }
    const pf::Geometry g = pf::load_geometry(options->platform_file);
    exit_code = options->workspace ? run_workspace(*options, g) : run_pose(*options, g);
  });
}

}  // namespace aw::apps
