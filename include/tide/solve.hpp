/// @file solve.hpp
/// @brief One call from a problem to a solution: transcribe, solve with Ipopt,
/// and interpolate.
///
/// Layer: top (uses nlp, ipopt, solution). Needs the tide::ipopt target.
#pragma once

#include <utility>

#include "tide/ipopt/solve.hpp"
#include "tide/nlp/transcribed_nlp.hpp"
#include "tide/solution.hpp"

namespace tide {

/// Result of solving an optimal-control problem: the NLP result (solver
/// coordinates, enough to warm-start the same transcription again) and the
/// solution in the problem's units. The objective is in the problem's units too.
struct OcpResult {
  nlp::Result nlp;
  Solution solution;
  double objective = 0;  ///< objective in the problem's units (unscaled)
  Index variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
  bool converged() const { return nlp::converged(nlp.status); }
};

/// Transcribes `problem` with `method` on `mesh` from `guess` and solves it.
/// A failed solve is reported in `result.nlp.status`, never thrown.
/// @throws tide::Error for bad input (bounds, guess, mesh, options).
template <class P>
OcpResult solve(P problem, transcription::Method method, const transcription::Mesh& mesh,
                const ocp::Guess& guess, const ipopt::Options& options = {},
                const nlp::Result* warm_start = nullptr) {
  nlp::TranscribedNlp<P> program(std::move(problem), method, mesh, guess);
  OcpResult result;
  result.nlp = ipopt::solve(program, options, warm_start);
  result.variables = program.variables();
  result.constraints = program.constraints();
  result.jacobian_nonzeros = program.jacobian_nonzeros();
  result.hessian_nonzeros = program.hessian_nonzeros();
  if (result.nlp.x.size() == program.variables()) {
    result.solution = Solution(program, std::span<const double>(result.nlp.x.data(),
                                                                 static_cast<std::size_t>(result.nlp.x.size())));
    result.objective = result.nlp.objective * program.objective_scale();
  }
  return result;
}

}  // namespace tide
