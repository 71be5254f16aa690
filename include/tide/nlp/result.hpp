/// @file result.hpp
/// @brief The outcome of an NLP solve: status, objective, primal-dual point, timings.
///
/// Layer: nlp (uses core). A failed solve is a status, never an exception.
#pragma once

#include <string>

#include "tide/core/types.hpp"

namespace tide::nlp {

/// Outcome of a solve (mirrors every Ipopt ApplicationReturnStatus).
enum class Status {
  Success,                      ///< converged to the requested tolerances
  AcceptableLevel,              ///< converged to the "acceptable" tolerances
  InfeasibleProblem,            ///< locally infeasible: constraints cannot be satisfied
  SearchDirectionTooSmall,      ///< no progress possible (often: converged as far as rounding allows)
  DivergingIterates,            ///< iterates grew without bound
  UserRequestedStop,            ///< a callback stopped the solve
  FeasiblePointFound,           ///< square problem: a feasible point was found
  MaxIterations,                ///< iteration limit reached
  RestorationFailed,            ///< the feasibility restoration phase failed
  ErrorInStepComputation,       ///< the linear solver failed repeatedly
  MaxCpuTime,                   ///< CPU time limit reached
  NotEnoughDegreesOfFreedom,    ///< more equality constraints than variables
  InvalidProblemDefinition,     ///< the problem as given is inconsistent
  InvalidOption,                ///< an option was rejected
  InvalidNumberDetected,        ///< NaN or Inf in a function or derivative value
  UnrecoverableException,       ///< the solver hit an internal exception
  NonSolverException,           ///< a user function threw during the solve
  InsufficientMemory,           ///< out of memory
  InternalError,                ///< unknown solver failure
  NotSolved                     ///< no solve was attempted
};

inline std::string to_string(Status s) {
  switch (s) {
    case Status::Success: return "success";
    case Status::AcceptableLevel: return "acceptable";
    case Status::InfeasibleProblem: return "infeasible";
    case Status::SearchDirectionTooSmall: return "search_direction_too_small";
    case Status::DivergingIterates: return "diverging_iterates";
    case Status::UserRequestedStop: return "user_requested_stop";
    case Status::FeasiblePointFound: return "feasible_point_found";
    case Status::MaxIterations: return "max_iterations";
    case Status::RestorationFailed: return "restoration_failed";
    case Status::ErrorInStepComputation: return "error_in_step_computation";
    case Status::MaxCpuTime: return "max_cpu_time";
    case Status::NotEnoughDegreesOfFreedom: return "not_enough_degrees_of_freedom";
    case Status::InvalidProblemDefinition: return "invalid_problem_definition";
    case Status::InvalidOption: return "invalid_option";
    case Status::InvalidNumberDetected: return "invalid_number_detected";
    case Status::UnrecoverableException: return "unrecoverable_exception";
    case Status::NonSolverException: return "non_solver_exception";
    case Status::InsufficientMemory: return "insufficient_memory";
    case Status::InternalError: return "internal_error";
    case Status::NotSolved: return "not_solved";
  }
  return "unknown";
}

/// True for the statuses that mean "this point is an optimum" (success or acceptable level).
inline bool converged(Status s) { return s == Status::Success || s == Status::AcceptableLevel; }

/// Wall-clock seconds of a solve, split by who spent them.
struct Timings {
  double total = 0;        ///< whole solve
  double functions = 0;    ///< objective and constraint values
  double derivatives = 0;  ///< gradient, Jacobian and Hessian values
  double solver = 0;       ///< the rest: linear algebra and the solver's own work
};

/// Everything a solve returns; enough to warm-start a later solve of the same NLP.
/// All vectors are in the coordinates of the NLP that was solved.
struct Result {
  Status status = Status::NotSolved;
  std::string message;       ///< the solver's explanation of the status
  double objective = 0;      ///< f at x
  int iterations = 0;
  VectorXd x;                ///< primal point
  VectorXd z_lower, z_upper; ///< bound multipliers
  VectorXd lambda;           ///< constraint multipliers
  VectorXd g;                ///< constraint values at x
  Timings seconds;
  long function_evaluations = 0, derivative_evaluations = 0;
};

}  // namespace tide::nlp
