/// @file fowt.hpp
/// @brief The one header a user of the FOWT example includes: the spar-buoy floating offshore
/// wind turbine of Bayat, Lee & Allison (NREL 5 MW on OC3-Hywind), reduced-order 4-DOF model,
/// BEM rotor tables, catenary and neural-network mooring, wind, waves, tower, equilibrium and
/// free-decay tools. See docs/fowt.md.
///
/// Layer: examples/fowt (namespace fowt); pulls in every sibling header in dependency order.
#pragma once

// Data and constants.
#include <tide/tide.hpp>

#include "fowt/turbine.hpp"
#include "fowt/design.hpp"
// Aerodynamics (docs/fowt/aerodynamics.md).
#include "fowt/airfoil.hpp"
#include "fowt/blade.hpp"
#include "fowt/bem.hpp"
#include "fowt/rotor_tables.hpp"
// Mooring (docs/fowt/mooring.md).
#include "fowt/mooring_catenary.hpp"
#include "fowt/mooring_nn.hpp"
#include "fowt/mooring.hpp"
// Environment and structure.
#include "fowt/wind.hpp"
#include "fowt/waves.hpp"
#include "fowt/tower.hpp"
#include "fowt/hydrostatics.hpp"
#include "fowt/hydrodynamics.hpp"
// The plant and its analyses.
#include "fowt/model.hpp"
#include "fowt/equilibrium.hpp"
#include "fowt/decay.hpp"
// The inner loop of the paper: OLOC per wind bin, simulation, AEP.
#include "fowt/oloc.hpp"
#include "fowt/simulate.hpp"
#include "fowt/inner_loop.hpp"
#include "fowt/oloc_output.hpp"
#include "fowt/process_pool.hpp"
#include "fowt/aep.hpp"
#include "fowt/rainflow.hpp"
#include "fowt/fatigue.hpp"

#include "fowt/shell_buckling.hpp"
#include "fowt/design_space.hpp"
#include "fowt/codesign.hpp"
