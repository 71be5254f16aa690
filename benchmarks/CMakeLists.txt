# Benchmarks (built only with -DTIDE_BUILD_BENCHMARKS=ON).
#
#   tide_bench_mesh_refinement  overhead of automatic mesh refinement (bench_mesh_refinement.cpp)
#   assembly/                   tide_bench_assembly, tide_bench_dual: derivative assembly against
#                               its peers, dual-number throughput
#   fowt/                       tide_bench_fowt: the FOWT inner loop (needs the examples)
#   tide_cmaes_vs_pagmo         tide's CMA-ES against pagmo2's cmaes in the same run (only if pagmo
#                               is found: Debian's libpagmo-dev installs pagmo-config.cmake, which
#                               find_package(Pagmo CONFIG) finds, and the imported target Pagmo::pagmo)
#
# Results quoted in docs/benchmarks.md come with the command that produced them.

find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)

# --- mesh refinement on the hypersensitive problem (solves with Ipopt) -----------------------
if(TARGET tide::ipopt)
  add_executable(tide_bench_mesh_refinement ${CMAKE_CURRENT_SOURCE_DIR}/bench_mesh_refinement.cpp)
  target_link_libraries(tide_bench_mesh_refinement PRIVATE tide::ipopt benchmark::benchmark
                        benchmark::benchmark_main Threads::Threads tide_project_warnings)
  target_include_directories(tide_bench_mesh_refinement PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# --- CMA-ES against pagmo2 (benchmark-only dependency) -------------------------------------
find_package(Pagmo CONFIG QUIET)
if(Pagmo_FOUND AND TARGET Pagmo::pagmo)
  add_executable(tide_cmaes_vs_pagmo ${CMAKE_CURRENT_SOURCE_DIR}/cmaes_vs_pagmo.cpp)
  target_link_libraries(tide_cmaes_vs_pagmo PRIVATE tide::tide Pagmo::pagmo Threads::Threads
                        tide_project_warnings)
  message(STATUS "tide benchmarks: pagmo ${Pagmo_VERSION} found, building tide_cmaes_vs_pagmo")
else()
  message(WARNING "tide benchmarks: pagmo2 NOT found, tide_cmaes_vs_pagmo (CMA-ES against pagmo's cmaes) "
                  "is not built. Install it with `apt-get install -y libpagmo-dev` (Debian) and re-run cmake.")
endif()

add_subdirectory(assembly)
add_subdirectory(fowt)
