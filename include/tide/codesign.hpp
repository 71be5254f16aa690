/// @file codesign.hpp
/// @brief Nested control co-design (CMA-ES over a plant vector, optimal-control
/// scenarios inside), archived in SQLite, on local processes or MPI ranks.
/// Link tide::codesign (and tide::mpi for the MPI backend). docs/codesign.md.
#pragma once

#include "tide/codesign/archive.hpp"
#include "tide/codesign/backend.hpp"
#include "tide/codesign/launch.hpp"
#include "tide/codesign/nested.hpp"
#include "tide/codesign/process_pool.hpp"
#include "tide/codesign/progress.hpp"
#include "tide/codesign/study.hpp"
#include "tide/codesign/warm_start.hpp"
#include "tide/codesign/wire.hpp"
