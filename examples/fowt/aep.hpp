/// @file aep.hpp
/// @brief Annual energy production of a plant design (paper eqs. 10-12):
/// AEP = 8760 h * sum_j P(u_j) P_out(u_j) over the 23 Weibull bins, each P_out
/// from the bin's OLOC, bins solved in parallel worker processes.
///
/// Layer: examples/fowt; uses inner_loop.hpp, process_pool.hpp, wind.hpp.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fowt/inner_loop.hpp"
#include "fowt/process_pool.hpp"
#include "fowt/wind.hpp"

namespace fowt {

inline constexpr double hours_per_year = 8760.0;

struct AepOptions {
  OlocSettings settings{};
  OlocMethod method{};
  int workers = 0;          ///< worker processes; 0 = the machine's cores
  bool warm_start = false;  ///< start each bin from its neighbour's solution (same worker)
};

struct AepResult {
  std::vector<BinResult> bins;
  double aep_gwh = 0;       ///< over the converged bins only
  bool complete = false;    ///< every bin converged (success or acceptable level)
  double seconds = 0;       ///< wall time of the whole AEP
  std::vector<double> failed_winds;
};

inline nlohmann::json bin_to_json(const BinResult& b) {
  return {{"wind_mps", b.wind_mps},       {"hub_wind_mps", b.hub_wind_mps},
          {"weight", b.weight},           {"p_out_w", b.p_out_w},
          {"status", tide::nlp::to_string(b.status)}, {"message", b.message},
          {"iterations", b.iterations},   {"seconds", b.seconds},
          {"max_stress_pa", b.max_stress_pa}, {"max_pitch_deg", b.max_pitch_deg},
          {"max_rotor_speed_radps", b.max_rotor_speed},
          {"max_generator_power_w", b.max_generator_power_w}};
}

/// Status from its name (inverse of tide::nlp::to_string).
inline tide::nlp::Status status_from_string(const std::string& s) {
  for (int k = 0; k <= static_cast<int>(tide::nlp::Status::NotSolved); ++k)
    if (tide::nlp::to_string(static_cast<tide::nlp::Status>(k)) == s) return static_cast<tide::nlp::Status>(k);
  return tide::nlp::Status::InternalError;
}

inline BinResult bin_from_json(const nlohmann::json& j) {
  BinResult b;
  b.wind_mps = j.at("wind_mps");
  b.hub_wind_mps = j.at("hub_wind_mps");
  b.weight = j.at("weight");
  b.p_out_w = j.at("p_out_w");
  b.status = status_from_string(j.at("status"));
  b.message = j.at("message");
  b.iterations = j.at("iterations");
  b.seconds = j.at("seconds");
  b.max_stress_pa = j.at("max_stress_pa");
  b.max_pitch_deg = j.at("max_pitch_deg");
  b.max_rotor_speed = j.at("max_rotor_speed_radps");
  b.max_generator_power_w = j.at("max_generator_power_w");
  return b;
}

/// AEP from bins (weights and P_out filled): 8760 sum_j w_j P_out_j over converged bins [GWh].
inline double aep_gwh_of(const std::vector<BinResult>& bins) {
  double wh = 0;
  for (const auto& b : bins)
    if (b.converged()) wh += hours_per_year * b.weight * b.p_out_w;
  return wh / 1e9;
}

/// Solves the 23 bins of `design` and combines them into the AEP.
inline AepResult compute_aep(const PlantDesign& design, const AepOptions& options = {},
                             std::shared_ptr<const RotorTables> tables = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  validate(design);
  if (!tables) tables = rotor_tables_of(design);
  const WindBins bins = weibull_bins();
  const int workers = options.workers > 0
                          ? options.workers
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto lines = run_in_processes(
      wind_bin_count, workers,
      [&](int first, int last, const std::function<void(int, const std::string&)>& emit) {
        tide::nlp::Result previous;
        bool have_previous = false;
        for (int j = first; j < last; ++j) {
          BinResult b;
          try {
            const auto s = solve_oloc(design, tables, bins.speed[static_cast<std::size_t>(j)],
                                      options.settings, options.method,
                                      options.warm_start && have_previous ? &previous : nullptr);
            b = s.summary;
            if (s.summary.converged()) {
              previous = s.ocp.nlp;
              have_previous = true;
            }
          } catch (const std::exception& e) {
            b.wind_mps = bins.speed[static_cast<std::size_t>(j)];
            b.status = tide::nlp::Status::NotSolved;
            b.message = e.what();
          }
          b.weight = bins.weight[static_cast<std::size_t>(j)];
          emit(j, bin_to_json(b).dump());
        }
      });
  AepResult r;
  for (int j = 0; j < wind_bin_count; ++j) {
    BinResult b;
    if (lines[static_cast<std::size_t>(j)].empty()) {
      b.wind_mps = bins.speed[static_cast<std::size_t>(j)];
      b.weight = bins.weight[static_cast<std::size_t>(j)];
      b.status = tide::nlp::Status::InternalError;
      b.message = "the worker process solving this bin died before reporting it";
    } else {
      b = bin_from_json(nlohmann::json::parse(lines[static_cast<std::size_t>(j)]));
    }
    if (!b.converged()) r.failed_winds.push_back(b.wind_mps);
    r.bins.push_back(b);
  }
  r.aep_gwh = aep_gwh_of(r.bins);
  r.complete = r.failed_winds.empty();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace fowt
