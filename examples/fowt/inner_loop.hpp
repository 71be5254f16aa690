/// @file inner_loop.hpp
/// @brief Solves the OLOC of one wind bin for a plant design and summarises it
/// (P_out, status, iterations, time, maximum stress over all stations, ...).
///
/// Layer: examples/fowt; uses tide::solve and oloc.hpp.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <tide/solve.hpp>

#include "fowt/oloc.hpp"
#include "fowt/simulate.hpp"

namespace fowt {

/// How the OLOC is transcribed and solved.
struct OlocMethod {
  tide::transcription::Method method = tide::transcription::Method::Radau;
  int intervals = 25;        ///< mesh intervals over the 100-s horizon (docs/results.md: mesh study)
  int nodes = 4;             ///< LGR nodes per interval (radau only)
  double tolerance = 1e-6;   ///< Ipopt tol (objective scaled to MW)
  int max_iterations = 500;
  std::string mu_strategy = "adaptive";  ///< Ipopt's barrier update (adaptive or monotone)
  MooringModelKind mooring = MooringModelKind::NeuralNetwork;  ///< the paper's surrogate
  /// The mesh this method uses (Hermite-Simpson and trapezoidal get as many
  /// points as Radau: intervals * nodes segments for trapezoidal, half for HS).
  tide::transcription::Mesh mesh() const {
    using M = tide::transcription::Method;
    if (method == M::Trapezoidal) return tide::transcription::Mesh::uniform(intervals * nodes);
    if (method == M::HermiteSimpson) return tide::transcription::Mesh::uniform(intervals * nodes / 2);
    return tide::transcription::Mesh::uniform(intervals, nodes);
  }
};

/// Summary of one bin's solve.
struct BinResult {
  double wind_mps = 0;       ///< nominal (90-m) bin wind
  double hub_wind_mps = 0;   ///< mean hub wind with shear for the design's tower
  double weight = 0;         ///< normalised Weibull probability
  double p_out_w = 0;        ///< eq. 16 at the optimum [W]
  tide::nlp::Status status = tide::nlp::Status::NotSolved;
  std::string message;
  int iterations = 0;
  double seconds = 0;
  double max_stress_pa = 0;  ///< max |sigma| over all stations and mesh points [Pa]
  double max_pitch_deg = 0;  ///< max |platform pitch| [deg]
  double max_rotor_speed = 0;  ///< [rad/s]
  double max_generator_power_w = 0;
  bool converged() const { return tide::nlp::converged(status); }
};

/// A solved bin with everything needed to export or re-use it.
struct OlocSolution {
  BinResult summary;
  tide::OcpResult ocp;
  std::shared_ptr<FowtOcp> problem;
};

/// The rotor tables of a design's blade (the original blade when it has no blade design).
inline std::shared_ptr<const RotorTables> rotor_tables_of(const PlantDesign& design) {
  return std::make_shared<const RotorTables>(
      build_rotor_tables(design.blade ? blade_from_design(*design.blade) : baseline_blade()));
}

/// Builds the plant of `design` under the bin's 100-s wind profile.
inline FowtPlant make_bin_plant(const PlantDesign& design, std::shared_ptr<const RotorTables> tables,
                                double nominal_wind, MooringModelKind mooring) {
  PlantOptions po;
  po.mooring = mooring;
  return FowtPlant(design, std::move(tables),
                   WindProfile::paper_family(nominal_wind, design.tower.length), po);
}

/// Fills the summary's maxima from a solution (all stations, all mesh points).
inline void summarise(const FowtOcp& ocp, const tide::Solution& s, BinResult& r) {
  const FowtPlant& plant = ocp.plant();
  r.max_stress_pa = r.max_pitch_deg = r.max_rotor_speed = r.max_generator_power_w = 0;
  for (int pt = 0; pt < s.times().size(); ++pt) {
    const FowtPlant::State<double> x = s.states().row(pt).transpose();
    const double t = s.times()[pt];
    const auto a = plant.aerodynamics(x, t);
    r.max_stress_pa = std::max(r.max_stress_pa, plant.max_tower_stress_for(a.thrust, a.tower_drag,
                                                                          x(StateIndex::pitch)));
    r.max_pitch_deg = std::max(r.max_pitch_deg, std::abs(x(StateIndex::pitch)) * 180 / std::numbers::pi);
    r.max_rotor_speed = std::max(r.max_rotor_speed, x(StateIndex::rotor_speed));
    r.max_generator_power_w = std::max(r.max_generator_power_w, plant.generator_power(x));
  }
}

/// Solves the OLOC of `plant` (design and wind inside); `nominal_wind` labels the result.
/// A failed solve is a status in the summary; bad input throws tide::Error.
inline OlocSolution solve_oloc_for(const FowtPlant& plant, double nominal_wind,
                                   const OlocSettings& settings = {}, const OlocMethod& method = {},
                                   const tide::nlp::Result* warm = nullptr) {
  const PlantDesign& design = plant.design();
  const StressStationSelection stations = select_stress_stations(plant);
  const OlocInitialPoint start = oloc_initial_point(plant, plant.wind().speed(0.0), settings, stations);
  OlocSolution out;
  out.problem = std::make_shared<FowtOcp>(plant, start.equilibrium.state, settings, stations);
  const auto options = tide::ipopt::Options()
                           .set("tol", method.tolerance)
                           .set("max_iter", method.max_iterations)
                           .set("mu_strategy", method.mu_strategy);
  out.ocp = tide::solve(*out.problem, method.method, method.mesh(), out.problem->guess(), options, warm);
  BinResult& r = out.summary;
  r.wind_mps = nominal_wind;
  r.hub_wind_mps = nominal_wind * shear_factor(design.tower.length);
  r.status = out.ocp.nlp.status;
  r.message = out.ocp.nlp.message;
  r.iterations = out.ocp.nlp.iterations;
  r.seconds = out.ocp.nlp.seconds.total;
  r.p_out_w = -out.ocp.objective;
  if (out.ocp.solution.times().size() > 0) summarise(*out.problem, out.ocp.solution, r);
  return out;
}

/// Solves the OLOC of the bin with nominal wind `nominal_wind` (the paper's
/// 100-s profile family with the design's shear).
inline OlocSolution solve_oloc(const PlantDesign& design, std::shared_ptr<const RotorTables> tables,
                               double nominal_wind, const OlocSettings& settings = {},
                               const OlocMethod& method = {}, const tide::nlp::Result* warm = nullptr) {
  return solve_oloc_for(make_bin_plant(design, std::move(tables), nominal_wind, method.mooring),
                        nominal_wind, settings, method, warm);
}

/// The solution's controls sampled every dt seconds (for forward simulation).
inline ControlTrajectory controls_of(const tide::Solution& s, double dt = 0.02) {
  ControlTrajectory c;
  const int n = static_cast<int>(std::round((s.tf() - s.t0()) / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(s.tf(), s.t0() + k * dt);
    const Eigen::VectorXd u = s.control(t);
    c.time.push_back(t);
    c.torque_rate.push_back(u(0));
    c.pitch_rate.push_back(u(1));
  }
  return c;
}

}  // namespace fowt
