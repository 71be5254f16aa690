/// @file oloc_output.hpp
/// @brief CSV export of OLOC trajectories (states, controls, P_a, P_u, stress,
/// relative wind, C_P), sampled on a uniform grid through the solution's
/// interpolation, as read by scripts/plot_fowt.py and `fowt simulate`.
///
/// Layer: examples/fowt.
#pragma once

#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>

#include <tide/core/error.hpp>
#include <tide/solution.hpp>

#include "fowt/oloc.hpp"

namespace fowt {

/// Column names of the trajectory CSV (SI units; angles in radians unless _deg).
inline const char* oloc_csv_header() {
  return "t,surge_m,heave_m,platform_pitch_rad,surge_velocity_mps,heave_velocity_mps,"
         "pitch_rate_radps,rotor_speed_radps,generator_torque_nm,blade_pitch_rad,"
         "tau_g_rate_nm_s,blade_pitch_rate_rad_s,hub_wind_mps,relative_wind_mps,tip_speed_ratio,cp,"
         "aero_power_w,generator_power_w,max_stress_pa";
}

/// Writes the trajectory of `solution` every `dt` seconds.
inline void write_oloc_csv(const std::string& path, const FowtOcp& ocp, const tide::Solution& solution,
                           double dt = 0.25) {
  std::ofstream out(path);
  TIDE_CHECK(out.good(), tide::ParseError, "cannot write the trajectory file '" << path << "'");
  out << oloc_csv_header() << "\n" << std::setprecision(10);
  const FowtPlant& plant = ocp.plant();
  const double t0 = solution.t0(), tf = solution.tf();
  const int n = static_cast<int>(std::round((tf - t0) / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(tf, t0 + k * dt);
    const FowtPlant::State<double> x = solution.state(t);
    const Eigen::VectorXd u = solution.control(t);
    const auto a = plant.aerodynamics(x, t);
    out << t;
    for (int i = 0; i < FowtPlant::nx; ++i) out << "," << x(i);
    out << "," << u(0) << "," << u(1) << "," << a.hub_wind << "," << a.relative_wind << ","
        << a.tip_speed_ratio << "," << a.cp << "," << a.power << "," << plant.generator_power(x) << ","
        << plant.max_tower_stress_for(a.thrust, a.tower_drag, x(StateIndex::pitch)) << "\n";
  }
}

}  // namespace fowt
