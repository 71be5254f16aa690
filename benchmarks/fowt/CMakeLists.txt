# FOWT benchmarks: one bin's OLOC solve, the whole AEP, and derivative
# assembly of the FOWT NLP (needs the FOWT example's target fowt_lib).
if(NOT TARGET fowt_lib)
  message(STATUS "tide benchmarks: fowt_lib not built (examples off), skipping tide_bench_fowt")
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(tide_bench_fowt bench_fowt.cpp)
target_link_libraries(tide_bench_fowt PRIVATE fowt_lib benchmark::benchmark tide_project_warnings)
