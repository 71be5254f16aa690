# Benchmarks (built only with -DTIDE_BUILD_BENCHMARKS=ON).
#
#   tide_benchmarks      one Google Benchmark executable from every benchmarks/bench_*.cpp
#   <folder>/            every subfolder with a CMakeLists.txt (e.g. assembly/) is added as is
#   tide_cmaes_vs_pagmo  tide's CMA-ES against pagmo2's cmaes in the same run (only if pagmo
#                        is found: Debian's libpagmo-dev installs pagmo-config.cmake, which
#                        find_package(Pagmo CONFIG) finds, and the imported target Pagmo::pagmo)
#
# Results quoted in docs/benchmarks.md come with the command that produced them.

find_package(Threads REQUIRED)

# --- Google Benchmark suite: add a file named bench_<topic>.cpp to extend it ---------------
file(GLOB tide_benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(tide_benchmark_sources)
  find_package(benchmark REQUIRED)
  add_executable(tide_benchmarks ${tide_benchmark_sources})
  target_link_libraries(tide_benchmarks PRIVATE tide::tide benchmark::benchmark benchmark::benchmark_main
                        Threads::Threads tide_project_warnings)
  if(TARGET tide::ipopt)
    target_link_libraries(tide_benchmarks PRIVATE tide::ipopt)
  endif()
  target_include_directories(tide_benchmarks PRIVATE ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "tide benchmarks: no benchmarks/bench_*.cpp yet, target tide_benchmarks not created")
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

# --- benchmark families in their own folders (e.g. assembly/): each folder with a CMakeLists.txt
file(GLOB tide_benchmark_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT tide_benchmark_children)
foreach(child ${tide_benchmark_children})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
