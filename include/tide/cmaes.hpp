/// @file cmaes.hpp
/// @brief CMA-ES for the co-design outer loop: the entry header of tide's
/// CMA-ES (options, ask/tell optimiser, bounds, IPOP restarts, uncertainty
/// handling, exact save/restore, a thread-pool minimize()).
///
/// Layer: cmaes (depends on core/ and Eigen only). See docs/cmaes.md.
///
/// @code
/// tide::cmaes::Options o;
/// o.x0 = Eigen::VectorXd::Constant(4, 0.5);
/// o.lower = Eigen::VectorXd::Zero(4);
/// o.upper = Eigen::VectorXd::Ones(4);
/// o.sigma0 = 0.3;  // a fraction of the box width
/// o.seed = 42;
/// tide::cmaes::Result r = tide::cmaes::minimize(f, o);
/// @endcode
#pragma once

#include "tide/cmaes/bounds.hpp"
#include "tide/cmaes/minimize.hpp"
#include "tide/cmaes/optimizer.hpp"
#include "tide/cmaes/options.hpp"
#include "tide/cmaes/random.hpp"
#include "tide/cmaes/state_text.hpp"
