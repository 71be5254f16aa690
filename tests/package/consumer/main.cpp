// Solves the minimum-time double integrator with the installed tide and
// checks the known optimum tf* = 2 (exit code 0 on success).
#include <tide/tide.hpp>
#ifdef CONSUMER_WITH_SUITESPARSE
#include <tide/sensitivity.hpp>
#endif

#include <cmath>
#include <iostream>

struct DoubleIntegrator {
  static constexpr int nx = 2, nu = 1;
  template <class T>
  void dynamics(const tide::Vec<T, 2>& x, const tide::Vec<T, 1>& u, const tide::Vec<T, 0>&,
                const T&, tide::Vec<T, 2>& xdot) const {
    xdot(0) = x(1);
    xdot(1) = u(0);
  }
  template <class T>
  T terminal_cost(const tide::Vec<T, 2>&, const tide::Vec<T, 2>&, const T& t0, const T& tf,
                  const tide::Vec<T, 0>&) const {
    return tf - t0;
  }
  tide::ocp::Bounds<DoubleIntegrator> bounds() const {
    tide::ocp::Bounds<DoubleIntegrator> b;
    b.fix_initial_state(tide::Vec<double, 2>(0, 0));
    b.fix_final_state(tide::Vec<double, 2>(1, 0));
    b.u_lower(0) = -1;
    b.u_upper(0) = 1;
    b.tf_lower = 0.5;
    b.tf_upper = 5;
    return b;
  }
};

int main() {
  const auto guess = tide::ocp::Guess::linear(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                              Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 0, 1);
  const auto result = tide::solve(DoubleIntegrator{}, tide::Method::HermiteSimpson,
                                  tide::Mesh::uniform(20), guess);
  std::cout << "tf = " << result.objective << " (" << tide::nlp::to_string(result.nlp.status) << ")\n";
  bool ok = result.converged() && std::abs(result.objective - 2.0) < 1e-6;
#ifdef CONSUMER_WITH_SUITESPARSE
  tide::nlp::TranscribedNlp<DoubleIntegrator> program(DoubleIntegrator{}, tide::Method::HermiteSimpson,
                                                      tide::Mesh::uniform(20), guess);
  const tide::Diagnosis diagnosis = tide::diagnose(program);
  std::cout << diagnosis.report();
  ok = ok && diagnosis.full_rank();
#endif
  return ok ? 0 : 1;
}
