#include "aircraft/landing_gear.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aircraft/reference_point.hpp"
#include "common/units.hpp"

namespace aw::aircraft {

namespace {

double smooth_sign(double x) {
  return x / std::sqrt(1.0 + x * x);
}

}  // namespace

double runway_roughness_m(const RunwayParams& r, double distance_m) {
  if (r.roughness_amplitude_m == 0.0) return 0.0;
  const double k = 2.0 * std::numbers::pi / r.roughness_wavelength_m;
  return r.roughness_amplitude_m *
         (std::sin(k * distance_m) + 0.5 * std::sin(k * distance_m / 0.37)) / 1.5;
}

double contact_height_m(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                        const Eigen::Vector3d& cg_m, double rolled_distance_m) {
  const Eigen::Vector3d r_n = fc.r_nb * (c.position_m - cg_m);
  const double ground = runway_roughness_m(p.runway, rolled_distance_m + c.position_m.x());
  return fc.height_agl_m - r_n.z() - ground;
}

double contact_root_m(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                      const Eigen::Vector3d& cg_m, double rolled_distance_m) {
  const double h_flat = fc.height_agl_m - fc.r_nb.row(2).dot(c.position_m - cg_m);
  if (h_flat >= 2.0 * p.runway.roughness_amplitude_m) return h_flat;
  return h_flat - runway_roughness_m(p.runway, rolled_distance_m + c.position_m.x());
}

bool contact_leaves_smoothly(const ContactPoint& c, const FlightCondition& fc,
                             const Eigen::Vector3d& cg_m) {
  const Eigen::Vector3d v_n = fc.v_ned_mps + fc.r_nb * fc.omega_b_radps.cross(c.position_m - cg_m);
  return c.damping_nspm * v_n.z() <= 0.0;
}

ContactLoad contact_load(const GearParams& p, const ContactPoint& c, const FlightCondition& fc,
                         const Eigen::Vector3d& cg_m, double rolled_distance_m) {
  ContactLoad load;
  load.r_b_m = c.position_m - cg_m;
  // contact_height_m in two parts: a point above the runway's highest bump is clear of it
  // whatever the roughness there, which then need not be evaluated.
  const double h_flat = fc.height_agl_m - fc.r_nb.row(2).dot(load.r_b_m);
  if (h_flat >= p.runway.roughness_amplitude_m) return load;
  const double h = h_flat - runway_roughness_m(p.runway, rolled_distance_m + c.position_m.x());
  if (h >= 0.0) return load;
  load.v_ned_mps = fc.v_ned_mps + fc.r_nb * fc.omega_b_radps.cross(load.r_b_m);
  load.normal_n = std::max(0.0, c.spring_npm * (-h) + c.damping_nspm * load.v_ned_mps.z());
  return load;
}

GearOutput gear_wrench(const GearParams& p, const FlightCondition& fc, const ControlInputs& u,
                       const Eigen::Vector3d& cg_m, double rolled_distance_m) {
  GearOutput out;
  const double rudder = std::isfinite(u.rudder) ? std::clamp(u.rudder, -1.0, 1.0) : 0.0;
  const double tan_cornering = std::tan(p.cornering_slip_rad);
  for (const ContactPoint& c : p.points) {
    const ContactLoad load = contact_load(p, c, fc, cg_m, rolled_distance_m);
    const double normal = load.normal_n;
    if (normal == 0.0) continue;
    const Eigen::Vector3d& r_b = load.r_b_m;
    const Eigen::Vector3d& v_n = load.v_ned_mps;
    ++out.points_in_contact;
    // The wheel's heading in the runway plane. Steering turns the wheel the way the
    // rudder pedal does: positive rudder (trailing edge left) yaws left, so the wheel
    // turns left.
    const double steer = -rudder * c.max_steer_rad;
    Eigen::Vector3d heading_n = fc.r_nb.col(0);
    if (steer != 0.0) heading_n = fc.r_nb * Eigen::Vector3d(std::cos(steer), std::sin(steer), 0.0);
    Eigen::Vector3d along(heading_n.x(), heading_n.y(), 0.0);
    Eigen::Vector3d force_n(0.0, 0.0, -normal);
    const double along_norm = along.norm();
    if (along_norm > 1e-6) {
      along /= along_norm;
      const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
      double brake = 0.0;
      if (c.brake == BrakeGroup::left) brake = u.brake_left;
      if (c.brake == BrakeGroup::right) brake = u.brake_right;
      brake = std::isfinite(brake) ? std::clamp(brake, 0.0, 1.0) : 0.0;
      const double mu_roll = c.rolling_friction + brake * (c.braking_friction - c.rolling_friction);
      const double v_roll = v_n.dot(along);
      const double v_side = v_n.dot(across);
      const double v_cornering = v_roll * tan_cornering;
      const double v_y = std::sqrt(p.slip_speed_mps * p.slip_speed_mps + v_cornering * v_cornering);
      force_n += -mu_roll * normal * smooth_sign(v_roll / p.slip_speed_mps) * along -
                 c.side_friction * normal * smooth_sign(v_side / v_y) * across;
    }
    const Eigen::Vector3d force_b = fc.r_nb.transpose() * force_n;
    out.force_b_n += force_b;
    out.moment_b_nm += r_b.cross(force_b);
  }
  return out;
}

RunwayParams read_runway_params(const YamlMap& runway) {
  RunwayParams r;
  r.roughness_amplitude_m = runway.get_or<double>("roughness_amplitude_m", 0.0);
  if (r.roughness_amplitude_m < 0.0 || r.roughness_amplitude_m > 0.5) {
    runway.fail("roughness_amplitude_m", "must lie in [0, 0.5]");
  }
  if (runway.has("roughness_wavelength_m")) {
    r.roughness_wavelength_m = runway.positive("roughness_wavelength_m");
  }
  runway.finish();
  return r;
}

GearParams read_gear_params(const YamlMap& gear) {
  GearParams p;
  p.slip_speed_mps = gear.positive("slip_speed_mps");
  p.cornering_slip_rad = gear.get_or<double>("cornering_slip_deg", 0.0) * units::deg;
  if (!(p.cornering_slip_rad >= 0.0 && p.cornering_slip_rad <= 30.0 * units::deg)) {
    gear.fail("cornering_slip_deg", "must lie in [0, 30]");
  }
  if (const auto runway = gear.optional_map("runway")) p.runway = read_runway_params(*runway);
  const YamlList contacts = gear.list("contacts");
  if (contacts.size() < 3) gear.fail("contacts", "needs at least three contact points");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const YamlMap m = contacts.map(i);
    ContactPoint c;
    c.name = m.get<std::string>("name");
    c.position_m = reference_point(m, "position_m");
    c.spring_npm = m.positive("spring_npm");
    c.damping_nspm = m.non_negative("damping_nspm");
    c.rolling_friction = m.in_range("rolling_friction", 0.0, 2.0);
    c.braking_friction = m.in_range("braking_friction", 0.0, 2.0);
    c.side_friction = m.in_range("side_friction", 0.0, 2.0);
    c.max_steer_rad = m.in_range("max_steer_deg", 0.0, 90.0) * units::deg;
    const auto brake = m.get<std::string>("brake");
    if (brake == "none") {
      c.brake = BrakeGroup::none;
    } else if (brake == "left") {
      c.brake = BrakeGroup::left;
    } else if (brake == "right") {
      c.brake = BrakeGroup::right;
    } else {
      m.fail("brake", "must be none, left or right (got '" + brake + "')");
    }
    m.finish();
    p.points.push_back(std::move(c));
  }
  gear.finish();
  return p;
}

}  // namespace aw::aircraft
