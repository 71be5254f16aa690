/// @file noise_test.cpp
/// @brief Uncertainty handling (UH-CMA-ES): on a Rosenbrock function with
/// additive uniform noise the run ends closer to the optimum with it than
/// without; on a noise-free function it stays inactive.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <tide/cmaes.hpp>

#include "support/objectives.hpp"
#include "support/sanitizer.hpp"

namespace {

using namespace tide::cmaes;
using tide::test::rosenbrock;

#ifdef TIDE_TEST_SANITIZED
constexpr int seeds = 3;
#else
constexpr int seeds = 11;
#endif

/// Distance of the final mean to the optimum (1, ..., 1) after a fixed budget.
double final_distance(bool uncertainty_handling, std::uint64_t seed) {
  Mt19937_64 noise(500 + seed);  // the objective's own generator
  auto noisy = [&](const Eigen::VectorXd& x) { return rosenbrock(x) + uniform_closed_open(noise); };
  Options o;
  o.x0 = Eigen::VectorXd::Constant(10, 0.1);
  o.sigma0 = 0.1;
  o.seed = seed;
  o.max_evaluations = 20000;
  o.tol_fun = 0.0;  // let both runs use the whole budget
  o.tol_x = 0.0;
  o.stagnation = false;
  o.noise.enabled = uncertainty_handling;
  const Result r = minimize(noisy, o);
  EXPECT_EQ(r.termination, Termination::MaxEvaluations);
  return (r.mean - Eigen::VectorXd::Ones(10)).norm();
}

TEST(CmaesNoise, NoisyRosenbrockEndsCloserToTheOptimumWithUncertaintyHandling) {
  // Noise U[0, 1) added to f. Without handling, sigma collapses once the noise
  // dominates the f-differences and the mean stalls in the valley (distance
  // about 3); with handling, sigma is raised when the re-evaluations reorder
  // the ranks and the mean keeps moving along the valley.
  std::vector<double> with, without;
  int closer = 0;
  for (int s = 1; s <= seeds; ++s) {
    const double d0 = final_distance(false, static_cast<std::uint64_t>(s));
    const double d1 = final_distance(true, static_cast<std::uint64_t>(s));
    without.push_back(d0);
    with.push_back(d1);
    closer += d1 < d0 ? 1 : 0;
  }
  std::sort(with.begin(), with.end());
  std::sort(without.begin(), without.end());
  const double m_with = with[with.size() / 2];
  const double m_without = without[without.size() / 2];
  RecordProperty("median_distance_with", std::to_string(m_with));
  RecordProperty("median_distance_without", std::to_string(m_without));
  EXPECT_LT(m_with, 0.5 * m_without) << "with " << m_with << ", without " << m_without;
  EXPECT_GE(closer, seeds - seeds / 4) << "closer in " << closer << " of " << seeds << " seeds";
}

TEST(CmaesNoise, BatchHoldsReevaluationsAndNoNoiseIsMeasuredOnADeterministicFunction) {
  Options o;
  o.x0 = Eigen::VectorXd::Constant(10, 0.1);
  o.sigma0 = 0.1;
  o.seed = 4;
  o.target = 1e-8;
  o.noise.enabled = true;
  o.noise.max_evaluations_per_solution = 5;
  Optimizer es(o);
  int generations = 0;
  while (!es.stopped()) {
    const auto& batch = es.ask();
    const std::size_t lambda = static_cast<std::size_t>(es.population_size());
    EXPECT_GE(batch.size(), lambda + 2);  // 2 + lambda/20 = 2.5 re-evaluations, rounded at random
    EXPECT_LE(batch.size(), lambda + 3);
    // The re-evaluated points are the first ones of the population.
    for (std::size_t j = lambda; j < batch.size(); ++j) EXPECT_EQ(batch[j], batch[j - lambda]);
    std::vector<double> values;
    for (const auto& x : batch) values.push_back(rosenbrock(x));
    es.tell(values);
    EXPECT_LT(es.noise_level(), 0.0);  // identical re-evaluations: rank changes below the limit
    EXPECT_EQ(es.evaluations_per_solution(), 1);
    ++generations;
  }
  EXPECT_EQ(es.termination(), Termination::TargetValue);
  EXPECT_GT(generations, 100);
}

}  // namespace
