/// @file solve.hpp
/// @brief Solves any tide::nlp::Nlp with Ipopt and returns a tide::nlp::Result.
///
/// Layer: ipopt (includes Ipopt). Options pass through by name and type; an
/// unknown option, one of the wrong type or a rejected value throws
/// tide::OptionError before the solve. Every outcome of the solve itself
/// (infeasible, iteration limit, an exception in a user function) is a status.
#pragma once

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <sstream>
#include <string>
#include <variant>

#include "tide/core/error.hpp"
#include "tide/ipopt/options.hpp"
#include "tide/ipopt/tnlp_adapter.hpp"

namespace tide::ipopt {

namespace detail {

inline const char* type_name(Ipopt::RegisteredOptionType t) {
  switch (t) {
    case Ipopt::OT_Number: return "a number (double)";
    case Ipopt::OT_Integer: return "an integer (int)";
    case Ipopt::OT_String: return "a string";
    default: return "an unknown type";
  }
}

inline void apply_option(Ipopt::IpoptApplication& app, const std::string& name,
                         const Options::Value& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(name);
  TIDE_CHECK(Ipopt::IsValid(reg), OptionError,
             "Ipopt option '" << name << "' is unknown; see the Ipopt options reference");
  const Ipopt::RegisteredOptionType type = reg->Type();
  bool ok = false;
  std::ostringstream shown;
  if (const int* i = std::get_if<int>(&value)) {
    shown << *i;
    TIDE_CHECK(type == Ipopt::OT_Integer, OptionError,
               "Ipopt option '" << name << "' expects " << type_name(type) << "; got the integer "
                                << *i);
    ok = app.Options()->SetIntegerValue(name, *i);
  } else if (const double* d = std::get_if<double>(&value)) {
    shown << *d;
    TIDE_CHECK(type == Ipopt::OT_Number, OptionError,
               "Ipopt option '" << name << "' expects " << type_name(type) << "; got the number "
                                << *d);
    ok = app.Options()->SetNumericValue(name, *d);
  } else {
    const std::string& s = std::get<std::string>(value);
    shown << "'" << s << "'";
    TIDE_CHECK(type == Ipopt::OT_String, OptionError,
               "Ipopt option '" << name << "' expects " << type_name(type) << "; got the string '"
                                << s << "'");
    ok = app.Options()->SetStringValue(name, s);
  }
  TIDE_CHECK(ok, OptionError,
             "Ipopt rejected the value " << shown.str() << " of option '" << name
                                         << "' (outside its valid range or list)");
}

inline nlp::Status map_status(Ipopt::ApplicationReturnStatus s) {
  using S = nlp::Status;
  switch (s) {
    case Ipopt::Solve_Succeeded: return S::Success;
    case Ipopt::Solved_To_Acceptable_Level: return S::AcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected: return S::InfeasibleProblem;
    case Ipopt::Search_Direction_Becomes_Too_Small: return S::SearchDirectionTooSmall;
    case Ipopt::Diverging_Iterates: return S::DivergingIterates;
    case Ipopt::User_Requested_Stop: return S::UserRequestedStop;
    case Ipopt::Feasible_Point_Found: return S::FeasiblePointFound;
    case Ipopt::Maximum_Iterations_Exceeded: return S::MaxIterations;
    case Ipopt::Restoration_Failed: return S::RestorationFailed;
    case Ipopt::Error_In_Step_Computation: return S::ErrorInStepComputation;
    case Ipopt::Maximum_CpuTime_Exceeded: return S::MaxCpuTime;
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return S::NotEnoughDegreesOfFreedom;
    case Ipopt::Invalid_Problem_Definition: return S::InvalidProblemDefinition;
    case Ipopt::Invalid_Option: return S::InvalidOption;
    case Ipopt::Invalid_Number_Detected: return S::InvalidNumberDetected;
    case Ipopt::Unrecoverable_Exception: return S::UnrecoverableException;
    case Ipopt::NonIpopt_Exception_Thrown: return S::NonSolverException;
    case Ipopt::Insufficient_Memory: return S::InsufficientMemory;
    case Ipopt::Internal_Error: return S::InternalError;
  }
  return S::InternalError;
}

inline std::string status_message(nlp::Status s) {
  using S = nlp::Status;
  switch (s) {
    case S::Success: return "optimal solution found to the requested tolerances";
    case S::AcceptableLevel: return "solved to the acceptable tolerances (not the requested ones)";
    case S::InfeasibleProblem: return "converged to a point of local infeasibility";
    case S::SearchDirectionTooSmall: return "search direction became too small to make progress";
    case S::DivergingIterates: return "iterates diverged (the problem may be unbounded)";
    case S::UserRequestedStop: return "stopped by a user callback";
    case S::FeasiblePointFound: return "feasible point found (square problem)";
    case S::MaxIterations: return "maximum number of iterations exceeded";
    case S::RestorationFailed: return "the feasibility restoration phase failed";
    case S::ErrorInStepComputation: return "error in the step computation (linear solver)";
    case S::MaxCpuTime: return "maximum CPU time exceeded";
    case S::NotEnoughDegreesOfFreedom: return "not enough degrees of freedom (too many equalities)";
    case S::InvalidProblemDefinition: return "invalid problem definition";
    case S::InvalidOption: return "an Ipopt option was invalid";
    case S::InvalidNumberDetected: return "invalid number (NaN or Inf) in a function or derivative";
    case S::UnrecoverableException: return "Ipopt raised an unrecoverable exception";
    case S::NonSolverException: return "a user function threw an exception during the solve";
    case S::InsufficientMemory: return "insufficient memory";
    case S::InternalError: return "Ipopt internal error";
    case S::NotSolved: return "not solved";
  }
  return "unknown status";
}

}  // namespace detail

/// Solves `problem` with Ipopt. With `warm_start` (a result of the same NLP),
/// Ipopt starts from its primal-dual point (warm_start_init_point = yes unless
/// the options say otherwise).
/// @throws OptionError for an unknown option, a wrong type or a rejected value.
template <nlp::Nlp N>
nlp::Result solve(N& problem, const Options& options = {}, const nlp::Result* warm_start = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  detail::apply_option(*app, "print_level", 0);
  detail::apply_option(*app, "sb", std::string("yes"));
  if (warm_start != nullptr && !options.contains("warm_start_init_point"))
    detail::apply_option(*app, "warm_start_init_point", std::string("yes"));
  for (const auto& [name, value] : options.entries()) detail::apply_option(*app, name, value);

  Ipopt::SmartPtr<TnlpAdapter<N>> adapter = new TnlpAdapter<N>(problem, warm_start);
  nlp::Result result;
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
  result = adapter->result();
  result.status = detail::map_status(status);
  result.message = detail::status_message(result.status);
  if (!adapter->exception_message().empty()) result.message += ": " + adapter->exception_message();
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  result.seconds.total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.seconds.solver =
      std::max(0.0, result.seconds.total - result.seconds.functions - result.seconds.derivatives);
  return result;
}

}  // namespace tide::ipopt
