# A downstream project that uses an installed tide through find_package.
cmake_minimum_required(VERSION 3.25)
project(tide_consumer LANGUAGES CXX)
find_package(tide 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tide::ipopt)
# With SuiteSparse, the consumer also diagnoses its constraints (tide::suitesparse, found again
# by tideConfig.cmake through the FindSuiteSparse.cmake installed beside it).
if(TARGET tide::suitesparse)
  target_link_libraries(consumer PRIVATE tide::suitesparse)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_SUITESPARSE=1)
endif()
