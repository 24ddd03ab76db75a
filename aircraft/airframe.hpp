// The aircraft's ForceModel read from data: aerodynamics + engines + landing gear +
// flight-control actuators, summed about the CG (thesis eqs. 6.5, 6.17, 6.20).
//
//   F = F_aero + sum T_i d_i + F_gear
//   M = M_aero,ref + (p_ref - cg) x F_aero + sum [(p_i - cg) x T_i d_i - s_i Q_engine,i d_i]
//       + M_gear;   h_rotor = sum s_i I_i omega_i d_i + h_jet
// Own states, in this order: lagged surface deflections [rad], the alpha filter [rad]
// (alpha-dot c/2V from (alpha - alpha_f)/tau when a coefficient uses it), jet power [%],
// propeller speed [rad/s], rolled distance [m] (when the runway is rough).
// Positions are in the aircraft reference frame; body vectors from the CG are p - cg.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "aircraft/aerodynamics.hpp"
#include "aircraft/controls.hpp"
#include "aircraft/force_model.hpp"
#include "aircraft/landing_gear.hpp"
#include "aircraft/propulsion.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

struct AirframeParams {
  AeroParams aero;
  PropulsionParams propulsion;
  std::optional<GearParams> gear;
  ControlsParams controls;
  Eigen::Vector3d cg_m = Eigen::Vector3d::Zero();
};

// What the model computes at one instant besides the wrench, for tests and displays.
struct AirframeOutputs {
  Wrench total;
  AeroWrench aero;  // body axes, moment about the reference point
  AeroCoefficients coefficients;
  AirAngles air;
  double qbar_pa = 0.0;
  SurfaceDeflections surfaces;
  // Fixed-size so that evaluate() never allocates (it runs in every RHS call).
  std::array<double, max_engines> thrust_n{};    // jets then pistons
  std::array<double, max_engines> engine_rpm{};  // pistons
  GearOutput gear;
};

class Airframe final : public ForceModel {
 public:
  explicit Airframe(AirframeParams params);

  std::size_t state_size() const override { return state_size_; }
  void initial_state(const ControlInputs& controls, std::span<double> x) const override;
  void initial_state_at(const FlightCondition& condition, const ControlInputs& controls,
                        std::span<double> x) const override;
  Wrench evaluate(const FlightCondition& condition, const ControlInputs& controls,
                  std::span<const double> x, std::span<double> xdot) const override;
  double span_m() const override { return p_.aero.reference.span_m; }
  std::size_t root_count() const override;
  void roots(const FlightCondition& condition, std::span<const double> x,
             std::span<double> g) const override;
  bool continuous_at_rising_root(std::size_t i, const FlightCondition& condition,
                                 std::span<const double> x) const override;
  std::optional<std::uint64_t> loaded_contacts(const FlightCondition& condition,
                                               std::span<const double> x) const override;

  // evaluate() with every intermediate result.
  AirframeOutputs outputs(const FlightCondition& condition, const ControlInputs& controls,
                          std::span<const double> x, std::span<double> xdot) const;

  const AirframeParams& params() const { return p_; }

  // Index of the first state of each kind (meaningful when that kind exists).
  std::size_t jet_state(std::size_t i) const { return jet_first_ + i; }
  std::size_t propeller_state(std::size_t i) const { return piston_first_ + i; }

 private:
  double rolled_distance(std::span<const double> x) const;

  AirframeParams p_;
  std::array<std::optional<std::size_t>, surface_count> surface_state_{};
  std::optional<std::size_t> alpha_filter_state_;
  std::size_t jet_first_ = 0;
  std::size_t piston_first_ = 0;
  std::optional<std::size_t> distance_state_;
  std::size_t state_size_ = 0;
};

// Reads the root's `reference`, `aerodynamics`, `propulsion` (optional), `gear`
// (optional) and `controls` sections; never calls finish() on the root. Throws YamlError
// naming file, key and line; nothing is returned unless the whole of it is valid.
AirframeParams read_airframe_params(const YamlMap& root, const Eigen::Vector3d& cg_m);
std::unique_ptr<ForceModel> read_force_model(const YamlMap& root, const Eigen::Vector3d& cg_m);

}  // namespace aw::aircraft
