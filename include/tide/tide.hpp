/// @file tide.hpp
/// @brief Umbrella header of tide: every layer in dependency order. The Ipopt
/// adapter and solve() are included when Ipopt's headers are available (link
/// tide::ipopt); tide::tide alone gives everything else.
#pragma once

#include "tide/core/error.hpp"
#include "tide/core/types.hpp"
#include "tide/ad/ad.hpp"
#include "tide/ocp/bounds.hpp"
#include "tide/ocp/guess.hpp"
#include "tide/ocp/problem.hpp"
#include "tide/transcription/quadrature.hpp"
#include "tide/transcription/lagrange.hpp"
#include "tide/transcription/mesh.hpp"
#include "tide/transcription/layout.hpp"
#include "tide/transcription/transcription.hpp"
#include "tide/transcription/refinement.hpp"
#include "tide/sparse/pattern.hpp"
#include "tide/sparse/scatter_map.hpp"
#include "tide/nlp/nlp.hpp"
#include "tide/nlp/result.hpp"
#include "tide/nlp/transcribed_nlp.hpp"
#include "tide/nlp/derivative_check.hpp"
#include "tide/sim/dormand_prince.hpp"
#include "tide/solution.hpp"
#include "tide/error_estimate.hpp"
#include "tide/mesh_refinement.hpp"
#include "tide/cmaes.hpp"
#if __has_include(<IpTNLP.hpp>)
#include "tide/ipopt/options.hpp"
#include "tide/ipopt/solve.hpp"
#include "tide/solve.hpp"
#endif

namespace tide {
using ad::Dual;
using ad::Dual2;
using transcription::Mesh;
using transcription::Method;
}  // namespace tide
