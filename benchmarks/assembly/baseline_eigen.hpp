/// @file baseline_eigen.hpp
/// @brief Baseline 2: Eigen's own forward-mode scalar `Eigen::AutoDiffScalar`
/// (unsupported/Eigen/AutoDiff, the dual type behind Drake's trajectory optimisation, whose
/// AutoDiffXd is AutoDiffScalar<VectorXd>), dense per node block, with a fixed width
/// (derivatives Matrix<double, W, 1>) or a dynamic one (VectorXd, as Drake). Hessians nest
/// the scalar: AutoDiffScalar<Matrix<AutoDiffScalar<...>, W, 1>> (Eigen's own test
/// `test_autodiff_hessian` does the same), on phi = mu^T out + w (tf - t0) L.
///
/// Layer: benchmarks. The local blocks are scattered with the maps of node_assembly.hpp.
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "node_assembly.hpp"

namespace bench {

/// `Dynamic == true`: derivative vectors are VectorXd (heap per operation, Drake's
/// AutoDiffXd); otherwise Matrix<double, W, 1>.
template <class P, bool Dynamic>
class EigenAutoDiffBaseline {
 public:
  using Assembly = NodeAssembly<P>;
  static constexpr int W = Assembly::W, nout = Assembly::nout;
  static constexpr int D = Dynamic ? Eigen::Dynamic : W;
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, D, 1>>;

  explicit EigenAutoDiffBaseline(Assembly& assembly) : as_(assembly) {}

  void jacobian_values(std::span<const double> xs, std::span<double> values) {
    const double* x = as_.unscale(xs);
    as_.jacobian_begin(values);
    std::array<double, W> zv;
    std::array<double, nout * W> local{};
    for (int ci = 0; ci < as_.nodes(); ++ci) {
      as_.load(x, ci, zv.data());
      std::array<Inner, W> z;
      for (int a = 0; a < W; ++a) z[a] = Inner(zv[a], W, a);
      std::array<Inner, nout> out;
      node_out(as_.problem(), z.data(), as_.tau(ci), as_.t0(), as_.tf(), out.data());
      for (int o = 0; o < nout; ++o) {
        const auto& d = out[o].derivatives();
        for (int a = 0; a < W; ++a) local[o * W + a] = d.size() == 0 ? 0.0 : d(a);
      }
      as_.scatter_jacobian(ci, local.data(), values);
    }
  }

  void hessian_values(std::span<const double> xs, double sigma, std::span<const double> lambda,
                      std::span<double> values) {
    const double* x = as_.unscale(xs);
    as_.hessian_begin(values);
    std::array<double, W> zv;
    std::array<double, nout> mu;
    std::array<double, W * W> local{};
    for (int ci = 0; ci < as_.nodes(); ++ci) {
      as_.load(x, ci, zv.data());
      as_.multipliers(ci, lambda, mu.data());
      std::array<Outer, W> z;
      for (int a = 0; a < W; ++a) {
        typename Outer::DerType d(W);
        for (int b = 0; b < W; ++b) d(b) = Inner(b == a ? 1.0 : 0.0, Inner::DerType::Zero(W));
        z[a] = Outer(Inner(zv[a], W, a), d);
      }
      std::array<Outer, nout> out;
      node_out(as_.problem(), z.data(), as_.tau(ci), as_.t0(), as_.tf(), out.data());
      Outer phi(0.0);
      for (int o = 0; o < nout; ++o) phi += mu[o] * out[o];
      if constexpr (Assembly::has_cost)
        phi += as_.cost_weight(ci, sigma) *
               node_cost(as_.problem(), z.data(), as_.tau(ci), as_.t0(), as_.tf());
      const auto& d = phi.derivatives();
      for (auto [a, b] : as_.hess_slots()) {
        double v = 0.0;
        if (d.size() > 0 && d(a).derivatives().size() > 0) v = d(a).derivatives()(b);
        local[a * W + b] = v;
      }
      as_.scatter_hessian(ci, local.data(), values);
    }
  }

 private:
  Assembly& as_;
};

}  // namespace bench
