/// @file cmaes_vs_pagmo.cpp
/// @brief tide's CMA-ES against pagmo2's `cmaes` on the same functions in the
/// same run: evaluations to a target (median over seeds) and the algorithm's
/// own overhead per 10^5 evaluations, at n = 10 and n = 14. Prints the
/// Markdown tables of docs/benchmarks.md.
///
/// Layer: benchmark (uses cmaes.hpp and pagmo2; pagmo is a benchmark-only dependency).
///
/// Setup, identical for both: x0 = 0.1 * ones, initial step 0.1, default
/// population 4 + floor(3 ln n), no bounds in effect (pagmo needs a box: it is
/// [-10, 10]^n with force_bounds off, and its sigma0 is relative to the box
/// width, so sigma0 = 0.1 / 20), counts at generation granularity.
/// Overhead: repeated runs on the sphere (objective cost measured separately
/// and subtracted) until 10^5 evaluations; the best of `repeats` timings.
///
/// Usage: tide_cmaes_vs_pagmo [seeds=101] [repeats=5]
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <tide/cmaes.hpp>

namespace {

enum class Fn { Sphere, Ellipsoid, Rosenbrock };

const char* name(Fn f) {
  switch (f) {
    case Fn::Sphere: return "sphere";
    case Fn::Ellipsoid: return "ellipsoid (cond 1e6)";
    case Fn::Rosenbrock: return "Rosenbrock";
  }
  return "?";
}

double target(Fn f) { return f == Fn::Sphere ? 1e-9 : 1e-8; }

template <class V>
double evaluate(Fn f, const V& x, std::size_t n) {
  double s = 0.0;
  switch (f) {
    case Fn::Sphere:
      for (std::size_t i = 0; i < n; ++i) s += x[i] * x[i];
      break;
    case Fn::Ellipsoid:
      for (std::size_t i = 0; i < n; ++i)
        s += std::pow(1e6, static_cast<double>(i) / static_cast<double>(n - 1)) * x[i] * x[i];
      break;
    case Fn::Rosenbrock:
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = x[i] * x[i] - x[i + 1];
        const double b = x[i] - 1.0;
        s += 100.0 * a * a + b * b;
      }
      break;
  }
  return s;
}

int default_lambda(int n) { return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n)))); }

// ---------------------------------------------------------------- pagmo side
struct Counter {
  long long evaluations = 0;
  long long first_hit = -1;
  double target = 0.0;
};

struct PagmoProblem {
  std::size_t n = 10;
  Fn fn = Fn::Sphere;
  std::shared_ptr<Counter> counter = std::make_shared<Counter>();
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double f = evaluate(fn, x, n);
    ++counter->evaluations;
    if (counter->first_hit < 0 && f <= counter->target) counter->first_hit = counter->evaluations;
    return {f};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(n, -10.0), pagmo::vector_double(n, 10.0)};
  }
};

constexpr double pagmo_box_width = 20.0;

/// Evaluations (generation granularity) for pagmo's cmaes to reach the target; -1 if not within budget.
long long pagmo_evals_to_target(Fn fn, int n, unsigned seed, long long budget) {
  PagmoProblem udp;
  udp.n = static_cast<std::size_t>(n);
  udp.fn = fn;
  udp.counter->target = -1.0;  // the initial population does not count
  auto counter = udp.counter;
  pagmo::problem prob{udp};
  const int lambda = default_lambda(n);
  pagmo::population pop{prob, 0u, seed};
  for (int i = 0; i < lambda; ++i) pop.push_back(pagmo::vector_double(static_cast<std::size_t>(n), 0.1));
  counter->evaluations = 0;
  counter->target = target(fn);
  pagmo::algorithm algo{pagmo::cmaes(1u, -1, -1, -1, -1, 0.1 / pagmo_box_width, 0.0, 0.0, true, false, seed)};
  while (counter->first_hit < 0 && counter->evaluations < budget) pop = algo.evolve(pop);
  if (counter->first_hit < 0) return -1;
  return (counter->first_hit + lambda - 1) / lambda * lambda;
}

/// Seconds for pagmo's cmaes to spend `total` evaluations on the sphere in runs of `per_run`.
double pagmo_time(int n, long long total, long long per_run) {
  const int lambda = default_lambda(n);
  const auto gens = static_cast<unsigned>(per_run / lambda);
  const auto start = std::chrono::steady_clock::now();
  long long done = 0;
  unsigned seed = 1;
  while (done < total) {
    PagmoProblem udp;
    udp.n = static_cast<std::size_t>(n);
    udp.counter->target = -1.0;
    auto counter = udp.counter;
    pagmo::population pop{pagmo::problem{udp}, 0u, seed};
    for (int i = 0; i < lambda; ++i) pop.push_back(pagmo::vector_double(static_cast<std::size_t>(n), 0.1));
    pagmo::algorithm algo{pagmo::cmaes(gens, -1, -1, -1, -1, 0.1 / pagmo_box_width, 0.0, 0.0, false, false, seed)};
    pop = algo.evolve(pop);
    done += counter->evaluations;
    ++seed;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s * static_cast<double>(total) / static_cast<double>(done);
}

// ----------------------------------------------------------------- tide side
tide::cmaes::Options tide_options(int n, std::uint64_t seed) {
  tide::cmaes::Options o;
  o.x0 = Eigen::VectorXd::Constant(n, 0.1);
  o.sigma0 = 0.1;
  o.seed = seed;
  return o;
}

long long tide_evals_to_target(Fn fn, int n, std::uint64_t seed, long long budget, bool active = true) {
  tide::cmaes::Options o = tide_options(n, seed);
  o.active = active;
  o.target = target(fn);
  o.max_evaluations = budget;
  const auto nn = static_cast<std::size_t>(n);
  const auto r = tide::cmaes::minimize([&](const Eigen::VectorXd& x) { return evaluate(fn, x, nn); }, o);
  return r.termination == tide::cmaes::Termination::TargetValue ? r.evaluations : -1;
}

double tide_time(int n, long long total, long long per_run) {
  const auto start = std::chrono::steady_clock::now();
  long long done = 0;
  std::uint64_t seed = 1;
  const auto nn = static_cast<std::size_t>(n);
  while (done < total) {
    tide::cmaes::Options o = tide_options(n, seed++);
    o.max_evaluations = per_run;
    o.tol_fun = 0.0;
    o.tol_x = 0.0;
    const auto r = tide::cmaes::minimize([&](const Eigen::VectorXd& x) { return evaluate(Fn::Sphere, x, nn); }, o);
    done += r.evaluations;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s * static_cast<double>(total) / static_cast<double>(done);
}

/// Seconds for `total` sphere evaluations alone (the cost subtracted from both timings).
double objective_time(int n, long long total) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 0.1);
  volatile double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (long long i = 0; i < total; ++i) {
    x[i % n] += 1e-9;
    sink = sink + evaluate(Fn::Sphere, x, static_cast<std::size_t>(n));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Stats {
  double median = -1;
  double mean = 0;             // over successful runs
  double standard_error = 0;   // of that mean
  int successes = 0;
};

Stats summarise(std::vector<long long> v) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (auto& e : v) {
    if (e >= 0) {
      ++s.successes;
      sum += static_cast<double>(e);
      sum2 += static_cast<double>(e) * static_cast<double>(e);
    } else {
      e = 1LL << 60;  // a failure counts as worse than any success
    }
  }
  if (s.successes > 1) {
    const double k = s.successes;
    s.mean = sum / k;
    s.standard_error = std::sqrt(std::max(0.0, (sum2 - k * s.mean * s.mean) / (k - 1)) / k);
  }
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  const long long m = v[h];
  s.median = m >= (1LL << 60) ? -1 : static_cast<double>(m);
  return s;
}

std::string cell(const Stats& s, int seeds) {
  char buf[96];
  if (s.median < 0) {
    std::snprintf(buf, sizeof(buf), "not reached (%d/%d)", s.successes, seeds);
  } else {
    std::snprintf(buf, sizeof(buf), "%.0f (%.0f ± %.0f; %d/%d)", s.median, s.mean, s.standard_error, s.successes,
                  seeds);
  }
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 101;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  if (seeds < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: %s [seeds >= 1] [repeats >= 1]\n", argv[0]);
    return 2;
  }
  const long long budget = 100000;
  std::printf("Evaluations to target: median over %d seeds (mean ± standard error of the mean; successes), x0 = 0.1, "
              "step 0.1\n\n",
              seeds);
  std::printf("| n | function | target | tide (default, active CMA) | pagmo2 | tide / pagmo2 | tide, active = false |\n"
              "|---|---|---|---|---|---|---|\n");
  for (int n : {10, 14}) {
    for (Fn fn : {Fn::Sphere, Fn::Ellipsoid, Fn::Rosenbrock}) {
      std::vector<long long> t, p, q;
      for (int s = 1; s <= seeds; ++s) {
        t.push_back(tide_evals_to_target(fn, n, static_cast<std::uint64_t>(s), budget));
        p.push_back(pagmo_evals_to_target(fn, n, static_cast<unsigned>(s), budget));
        q.push_back(tide_evals_to_target(fn, n, static_cast<std::uint64_t>(s), budget, false));
      }
      const Stats st = summarise(t);
      const Stats sp = summarise(p);
      const Stats sq = summarise(q);
      char ratio[32] = "-";
      if (st.median > 0 && sp.median > 0) std::snprintf(ratio, sizeof(ratio), "%.2f", st.median / sp.median);
      std::printf("| %d | %s | %.0e | %s | %s | %s | %s |\n", n, name(fn), target(fn), cell(st, seeds).c_str(),
                  cell(sp, seeds).c_str(), ratio, cell(sq, seeds).c_str());
    }
  }
  const long long total = 100000;
  const long long per_run = 5000;
  std::printf("\nAlgorithm overhead per 10^5 evaluations (sphere, runs of %lld evaluations, objective time "
              "subtracted, best of %d)\n\n",
              per_run, repeats);
  std::printf("| n | lambda | tide [ms] | pagmo2 [ms] | tide / pagmo2 | objective alone [ms] |\n"
              "|---|---|---|---|---|---|\n");
  for (int n : {10, 14}) {
    double tt = 1e300, tp = 1e300, to = 1e300;
    for (int r = 0; r < repeats; ++r) {
      to = std::min(to, objective_time(n, total));
      tt = std::min(tt, tide_time(n, total, per_run));
      tp = std::min(tp, pagmo_time(n, total, per_run));
    }
    const double ot = std::max(0.0, tt - to);
    const double op = std::max(0.0, tp - to);
    std::printf("| %d | %d | %.1f | %.1f | %.2f | %.2f |\n", n, default_lambda(n), 1e3 * ot, 1e3 * op, ot / op,
                1e3 * to);
  }
  return 0;
}
