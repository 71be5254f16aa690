/// @file dense_output.hpp
/// @brief The result of a forward simulation: the accepted step grid, the states on it, the
/// outcome (status, counters) and the continuous extension (dense output) between the steps.
///
/// Layer: sim (depends on core and Eigen).
///
/// Each accepted step [t_k, t_k + h] stores the five coefficient vectors r_1..r_5 of the
/// quartic continuous extension of Dormand-Prince 5(4) in Hairer's form (Hairer, Norsett &
/// Wanner, "Solving Ordinary Differential Equations I", 2nd ed., Springer 1993, Sec. II.6;
/// routine CONTD5 of dopri5.f):
///   x(t_k + theta h) = r_1 + theta (r_2 + (1-theta) (r_3 + theta (r_4 + (1-theta) r_5))),
/// 0 <= theta <= 1. The coefficients are built by tide::sim::integrate
/// (<tide/sim/dormand_prince.hpp>); the interpolant is 4th order (local error O(h^5)),
/// continuous, and matches the step-end states and derivatives (C^1 across steps).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include "tide/core/error.hpp"
#include <utility>
#include <vector>

namespace tide::sim {

/// Outcome of a simulation. Only Success reaches tf; the others stop early and keep the
/// trajectory computed so far (valid on [t_begin(), t_end()]).
enum class SimulationStatus {
  Success,            ///< integrated to tf
  MaxStepsReached,    ///< DormandPrinceOptions::max_steps step attempts used before tf
  StepSizeUnderflow,  ///< the step size fell below the resolution of t (e.g. finite-time
                      ///< blow-up, a singularity, or a tolerance that cannot be met)
  NonFiniteState,     ///< the right-hand side or the state became NaN or infinite (also at
                      ///< t0), and no smaller step avoided it
};

/// Name of a status, e.g. "StepSizeUnderflow".
inline std::string to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::Success:
      return "Success";
    case SimulationStatus::MaxStepsReached:
      return "MaxStepsReached";
    case SimulationStatus::StepSizeUnderflow:
      return "StepSizeUnderflow";
    case SimulationStatus::NonFiniteState:
      return "NonFiniteState";
  }
  return "Unknown";
}

namespace detail {

/// Dense-output coefficients of one accepted step (see the file comment).
struct DenseStep {
  double t_start = 0;  ///< left end of the step
  double h = 0;        ///< step size used by the stages
  Eigen::MatrixXd r;   ///< (dim nx x 5) columns r_1..r_5
};

struct TrajectoryBuilder;

}  // namespace detail

/// A simulated trajectory with dense output, returned by tide::sim::integrate.
/// times() and states() are the accepted step grid (times()[0] = t0, strictly increasing,
/// the last time is tf exactly on Success); operator()(t) interpolates between them.
class Trajectory {
 public:
  SimulationStatus status = SimulationStatus::Success;  ///< outcome, see SimulationStatus
  std::string message;       ///< empty on Success, else what happened, where (t) and why
  long steps = 0;            ///< accepted steps
  long rejected_steps = 0;   ///< rejected step attempts (error test failed or non-finite)
  long rhs_evaluations = 0;  ///< calls of the right-hand side f

  /// True when the simulation reached tf.
  bool success() const { return status == SimulationStatus::Success; }

  /// The accepted step grid t0 = t_0 < t_1 < ... (dim steps + 1).
  const std::vector<double>& times() const { return times_; }
  /// The states on the grid (dim steps + 1, each dim nx).
  const std::vector<Eigen::VectorXd>& states() const { return states_; }

  /// First time of the trajectory (t0).
  double t_begin() const { return times_.empty() ? 0.0 : times_.front(); }
  /// Last time reached (tf on Success, earlier when the simulation stopped).
  double t_end() const { return times_.empty() ? 0.0 : times_.back(); }

  /// State at time t by the Dormand-Prince continuous extension; the stored step-end state
  /// exactly when t is a grid time.
  /// @param t time in [t_begin(), t_end()]
  /// @return (dim nx)
  /// @throws tide::BoundsError if t is outside [t_begin(), t_end()] or not finite
  Eigen::VectorXd operator()(double t) const {
    const std::size_t k = locate(t, "operator()");
    if (t == times_[k]) return states_[k];
    const detail::DenseStep& s = dense_[k];
    const double theta = (t - s.t_start) / s.h;
    const double theta1 = 1.0 - theta;
    return s.r.col(0) +
           theta *
               (s.r.col(1) + theta1 * (s.r.col(2) + theta * (s.r.col(3) + theta1 * s.r.col(4))));
  }

  /// Time derivative of the continuous extension at t (a 3rd-order approximation of
  /// f(t, x(t)); equal to it at the grid times up to rounding).
  /// @param t time in [t_begin(), t_end()]
  /// @return (dim nx)
  /// @throws tide::BoundsError if t is outside [t_begin(), t_end()] or not finite
  Eigen::VectorXd derivative(double t) const {
    TIDE_CHECK(!dense_.empty(), tide::BoundsError,
               "Trajectory::derivative: the trajectory has no accepted step (status "
                   << to_string(status) << "); expected at least one step");
    std::size_t k = locate(t, "derivative");
    if (k == dense_.size()) k = dense_.size() - 1;  // t == t_end: left step's end
    const detail::DenseStep& s = dense_[k];
    const double theta = (t - s.t_start) / s.h;
    const double theta1 = 1.0 - theta;
    const Eigen::VectorXd c = s.r.col(3) + theta1 * s.r.col(4);
    const Eigen::VectorXd b = s.r.col(2) + theta * c;
    const Eigen::VectorXd a = s.r.col(1) + theta1 * b;
    const Eigen::VectorXd dc = -s.r.col(4);
    const Eigen::VectorXd db = c + theta * dc;
    const Eigen::VectorXd da = -b + theta1 * db;
    return (a + theta * da) / s.h;
  }

  /// States at several times (each as operator()).
  /// @throws tide::BoundsError if a time is outside [t_begin(), t_end()]
  std::vector<Eigen::VectorXd> sample(const std::vector<double>& ts) const {
    std::vector<Eigen::VectorXd> out;
    out.reserve(ts.size());
    for (double t : ts) out.push_back((*this)(t));
    return out;
  }

 private:
  friend struct detail::TrajectoryBuilder;

  /// Index k of the step containing t (times_[k] <= t < times_[k+1]); k = last index when t
  /// is t_end.
  std::size_t locate(double t, const char* what) const {
    TIDE_CHECK(!times_.empty() && std::isfinite(t) && t >= times_.front() && t <= times_.back(),
               tide::BoundsError,
               "Trajectory::" << what << ": time t = " << t
                              << " is outside the simulated interval [" << t_begin() << ", "
                              << t_end()
                              << "]; expected t_begin() <= t <= t_end() (t_end() < tf when the "
                                 "simulation stopped early, see status and message)");
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    return static_cast<std::size_t>(it - times_.begin()) - 1;
  }

  std::vector<double> times_;
  std::vector<Eigen::VectorXd> states_;
  std::vector<detail::DenseStep> dense_;  // dense_[k] covers [times_[k], times_[k+1]]
};

namespace detail {

/// The integrator's write access to a Trajectory (keeps the public interface read-only).
struct TrajectoryBuilder {
  static void start(Trajectory& tr, double t0, const Eigen::VectorXd& x0) {
    tr.times_.assign(1, t0);
    tr.states_.assign(1, x0);
    tr.dense_.clear();
  }
  static void append(Trajectory& tr, double t_new, const Eigen::VectorXd& x_new, DenseStep step) {
    tr.times_.push_back(t_new);
    tr.states_.push_back(x_new);
    tr.dense_.push_back(std::move(step));
  }
};

}  // namespace detail

}  // namespace tide::sim
