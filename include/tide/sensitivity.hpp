/// @file sensitivity.hpp
/// @brief Post-optimal analysis of a solved problem: parametric sensitivities (dJ*/dp, dz*/dp,
/// dlambda*/dp, first-order predictions) and constraint diagnostics (rank, dependent
/// constraints by name). docs/sensitivity.md.
///
/// Layer: sensitivity (uses nlp, linalg). Needs SuiteSparse: link tide::suitesparse. Not part
/// of <tide/tide.hpp>, which needs Eigen only.
#pragma once

#include "tide/linalg/rank_revealing_qr.hpp"
#include "tide/linalg/symmetric_lu.hpp"
#include "tide/nlp/labels.hpp"
#include "tide/sensitivity/active_set.hpp"
#include "tide/sensitivity/diagnose.hpp"
#include "tide/sensitivity/nlp_matrices.hpp"
#include "tide/sensitivity/ocp.hpp"
#include "tide/sensitivity/parametric.hpp"
