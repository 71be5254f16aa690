/// @file run_example.hpp
/// @brief The command line shared by the classic examples: --method, mesh
/// options, --json; solves and prints the result beside the known optimum.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "tide/tide.hpp"

namespace classic {

template <class Problem>
int run_example(int argc, char** argv, const std::string& name, const std::string& description,
                const Problem& problem) {
  CLI::App app{description, name};
  std::string method = "radau";
  int intervals = 10, nodes = 4;
  double tol = 1e-10;
  bool json = false;
  app.add_option("--method", method, "trapezoidal | hermite-simpson | radau")
      ->check(CLI::IsMember({"trapezoidal", "hermite-simpson", "radau"}))
      ->capture_default_str();
  app.add_option("--intervals", intervals, "number of mesh intervals")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--nodes", nodes, "collocation nodes per interval (radau)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--tol", tol, "Ipopt tolerance")->capture_default_str();
  app.add_flag("--json", json, "print one JSON object");
  CLI11_PARSE(app, argc, argv);
  try {
    tide::ipopt::Options options;
    options.set("tol", tol);
    const auto mesh = tide::Mesh::uniform(intervals, nodes);
    const auto result =
        tide::solve(problem, tide::transcription::parse_method(method), mesh, problem.guess(), options);
    const double optimum = problem.known_optimum();
    const std::string status = tide::nlp::to_string(result.nlp.status);
    std::cout << std::setprecision(12);
    if (json) {
      std::cout << "{\"problem\":\"" << name << "\",\"method\":\"" << method
                << "\",\"intervals\":" << intervals << ",\"nodes\":" << nodes << ",\"status\":\""
                << status << "\",\"objective\":" << result.objective
                << ",\"known_optimum\":" << optimum
                << ",\"error\":" << std::abs(result.objective - optimum)
                << ",\"iterations\":" << result.nlp.iterations << ",\"n\":" << result.variables
                << ",\"m\":" << result.constraints << ",\"nnz_jac\":" << result.jacobian_nonzeros
                << ",\"nnz_hess\":" << result.hessian_nonzeros
                << ",\"seconds\":" << result.nlp.seconds.total << "}\n";
    } else {
      std::cout << name << " (" << method << ", " << intervals << " intervals"
                << (method == "radau" ? " x " + std::to_string(nodes) + " nodes" : "") << "): "
                << status << ", objective " << result.objective << " (known optimum " << optimum
                << ", error " << std::abs(result.objective - optimum) << "), "
                << result.nlp.iterations << " iterations, n = " << result.variables
                << ", m = " << result.constraints << ", " << result.nlp.seconds.total << " s\n";
    }
    return tide::nlp::converged(result.nlp.status) ? 0 : 1;
  } catch (const tide::Error& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace classic
